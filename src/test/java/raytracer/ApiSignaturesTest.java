package raytracer;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;
import static org.junit.jupiter.api.Assumptions.assumeTrue;

import java.io.IOException;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.List;

import org.junit.jupiter.api.Tag;
import org.junit.jupiter.api.Test;

import raytracer.check.course.ApiSignatures;

/**
 * Every class and member of the course API (the list {@code check} ships, a copy of
 * {@code ../shared/api-signatures.txt}) exists here with the same modifiers, types and exceptions.
 */
@Tag("project")
class ApiSignaturesTest {

    private static final Path SIGNATURES = Path.of("../shared/api-signatures.txt");

    @Test
    void everyListedSignature_existsWithTheSameShape() {
        final List<ApiSignatures.Declared> classes = ApiSignatures.bundled();
        final List<String> problems = new ArrayList<>();
        int members = 0;
        for (final ApiSignatures.Declared c : classes) {
            members += c.members().size();
            problems.addAll(c.problems());
        }

        assertTrue(members > 150, "only " + members + " members were read from " + ApiSignatures.RESOURCE);
        assertTrue(problems.isEmpty(), String.join("\n", problems));
    }

    @Test
    void bundledList_isTheCoursesList() throws IOException {
        assumeTrue(Files.exists(SIGNATURES), "skipped: " + SIGNATURES + " is absent (it lives outside the repository)");

        assertEquals(ApiSignatures.parse(Files.readAllLines(SIGNATURES)), ApiSignatures.bundled());
    }
}
