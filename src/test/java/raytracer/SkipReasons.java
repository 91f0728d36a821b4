package raytracer;

import java.util.Optional;

import org.junit.jupiter.api.extension.ExtensionContext;
import org.junit.jupiter.api.extension.TestWatcher;

/**
 * Says on the console, in one line, why a test was skipped (for want of the course's data in
 * ../shared, say): otherwise the reason is only in target/surefire-reports. Registered for every
 * test by the service file beside junit-platform.properties.
 */
public final class SkipReasons implements TestWatcher {

    @Override
    public void testAborted(final ExtensionContext context, final Throwable cause) {
        System.out.println("SKIPPED " + context.getRequiredTestClass().getSimpleName() + "." + context.getDisplayName()
                + ": " + Optional.ofNullable(cause.getMessage()).orElse(cause.toString()).lines().findFirst().orElse(""));
    }
}
