package raytracer;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertTrue;
import static org.junit.platform.engine.discovery.DiscoverySelectors.selectPackage;

import java.io.IOException;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.Set;
import java.util.TreeSet;

import org.junit.jupiter.api.Tag;
import org.junit.jupiter.api.Test;
import org.junit.platform.engine.support.descriptor.ClassSource;
import org.junit.platform.launcher.Launcher;
import org.junit.platform.launcher.LauncherDiscoveryRequest;
import org.junit.platform.launcher.TagFilter;
import org.junit.platform.launcher.TestIdentifier;
import org.junit.platform.launcher.TestPlan;
import org.junit.platform.launcher.core.LauncherDiscoveryRequestBuilder;
import org.junit.platform.launcher.core.LauncherFactory;

/**
 * The pom's course profile ({@code mvn -Pcourse test}) runs every test a student wrote, whatever its
 * package or name, and none of the project's: the project's tests carry the tag {@code project} (JUnit
 * 4: the category {@link ProjectTests}), which the profile leaves out; only the course's checks as
 * tests ({@code raytracer.course}) go without it.
 */
@Tag("project")
class CourseProfileTest {

    @Test
    void courseProfile_leavesOutTheProjectsTagsAndNoPackage() throws IOException {
        final String pom = Files.readString(Path.of("pom.xml"));
        final int at = pom.indexOf("<id>course</id>");
        final String profile = pom.substring(at, pom.indexOf("</profile>", at));

        assertTrue(profile.contains("<excludedGroups>project, raytracer.ProjectTests</excludedGroups>"), profile);
        assertFalse(profile.contains("<exclude>"), "a package left out would leave out a student's tests in it");
    }

    @Test
    void testsWithoutTheProjectsTags_areTheCoursesChecksAlone() {
        final LauncherDiscoveryRequest request = LauncherDiscoveryRequestBuilder.request().selectors(selectPackage("raytracer"))
                .filters(TagFilter.excludeTags("project", ProjectTests.class.getName())).build();
        final Launcher launcher = LauncherFactory.create();
        final TestPlan plan = launcher.discover(request);
        final Set<String> classes = new TreeSet<>();
        for (final TestIdentifier root : plan.getRoots())
            for (final TestIdentifier t : plan.getDescendants(root))
                t.getSource().filter(ClassSource.class::isInstance).map(s -> ((ClassSource) s).getClassName())
                        .ifPresent(classes::add);

        assertEquals(Set.of("raytracer.course.CourseChecksTest"), classes);
    }
}
