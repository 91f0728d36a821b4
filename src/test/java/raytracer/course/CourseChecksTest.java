package raytracer.course;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assumptions.assumeTrue;
import static org.junit.jupiter.api.DynamicTest.dynamicTest;

import java.util.List;
import java.util.stream.Stream;

import org.junit.jupiter.api.DynamicTest;
import org.junit.jupiter.api.TestFactory;

import raytracer.check.Checker;
import raytracer.check.Result;
import raytracer.check.course.Catalog;
import raytracer.check.course.Check;
import raytracer.check.course.Status;
import raytracer.sandbox.Confinement;

/**
 * What the course asks, as tests: each check of {@code check} that cites the course's text, run
 * against the classes this build compiled (the project's impl folder, or a student's put in
 * {@code src/impl/java}). {@code mvn -Pcourse test} runs these beside the course's own tests and
 * none of the project's, so that a student's impl folder gets a report of its own code.
 */
class CourseChecksTest {

    @TestFactory
    Stream<DynamicTest> courseCheck_passes() throws Exception {
        final List<String> names = Catalog.all().stream().filter(c -> c.basis().course()).map(Check::name).toList();

        final List<Result> results = Checker.run(
                new Checker.Options(null, null, null, 30, Double.POSITIVE_INFINITY, null, Confinement.available()), names)
                .results();

        return results.stream().map(r -> dynamicTest(r.section() + " " + r.name(), () -> {
            assumeTrue(r.status() != Status.SKIP, () -> "skipped: " + r.figure());
            assertEquals(Status.PASS, r.status(), r.name() + ": " + r.figure() + "; the course: " + r.basis().text());
        }));
    }
}
