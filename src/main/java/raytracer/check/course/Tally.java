package raytracer.check.course;

import java.util.ArrayList;
import java.util.List;

/**
 * The cases of one behaviour check: each is counted, and those that fail are kept with what was
 * expected, so that the verdict says which of them failed rather than only how many.
 */
final class Tally {

    /** A case that is expected to throw. */
    @FunctionalInterface
    interface Call {
        void run() throws Exception;
    }

    private int cases;
    private final List<String> failures = new ArrayList<>();

    /** Counts a case; a false condition fails it with the description. */
    void that(final boolean condition, final String description) {
        cases++;
        if (!condition)
            failures.add(description);
    }

    /** Counts a case that passes when actual lies within tolerance of expected. */
    void near(final double expected, final double actual, final double tolerance, final String what) {
        that(Math.abs(expected - actual) <= tolerance, what + " is " + actual + ", expected " + expected);
    }

    /** Counts a case that passes when the call throws exactly the given kind of exception (or a subclass). */
    void throwsOf(final Class<? extends Throwable> expected, final String what, final Call call) {
        try {
            call.run();
            that(false, what + " threw nothing, expected " + expected.getSimpleName());
        } catch (final Exception e) {
            that(expected.isInstance(e), what + " threw " + e.getClass().getSimpleName() + ", expected "
                    + expected.getSimpleName());
        }
    }

    /** Counts a case that passes when the call throws one of the given kinds of exception (or a subclass). */
    void throwsOneOf(final List<Class<? extends Throwable>> expected, final String what, final Call call) {
        final String names = String.join(" or ", expected.stream().map(Class::getSimpleName).toList());
        try {
            call.run();
            that(false, what + " threw nothing, expected " + names);
        } catch (final Exception e) {
            that(expected.stream().anyMatch(k -> k.isInstance(e)), what + " threw " + e.getClass().getSimpleName()
                    + ", expected " + names);
        }
    }

    /** Counts a case that passes when the call throws nothing. */
    void noThrow(final String what, final Call call) {
        try {
            call.run();
            that(true, what);
        } catch (final Exception e) {
            that(false, what + " threw " + e);
        }
    }

    Verdict verdict() {
        if (cases == 0)
            return Verdict.skip("no cases could be made");
        final Verdict v = failures.isEmpty() ? Verdict.pass(cases + (cases == 1 ? " case" : " cases"))
                : Verdict.fail(failures.size() + " of " + cases + " cases failed: " + String.join("; ", failures));
        return v.with("cases", cases).with("failed", failures.size());
    }
}
