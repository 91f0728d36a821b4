package raytracer.check.course;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.io.IOException;
import java.util.List;

import org.junit.jupiter.api.Tag;
import org.junit.jupiter.api.Test;

@Tag("project")
class ApiSignaturesCompatibilityTest {

    /** A class as a solution may write it: a final method, a method declaring fewer exceptions. */
    public static class Solution {
        public final int area(final int side) {
            return side * side;
        }

        public void read() throws IOException {
        }
    }

    private static List<String> problems(final String member) {
        return new ApiSignatures.Declared("public class " + Solution.class.getName() + " {", List.of(member))
                .problems();
    }

    @Test
    void problems_finalMethodWhereTheListsIsNot_none() {
        assertEquals(List.of(), problems("public int area(int);"));
    }

    @Test
    void problems_fewerExceptionsThanListed_none() {
        assertEquals(List.of(), problems("public void read() throws java.io.IOException, java.lang.InterruptedException;"));
    }

    @Test
    void problems_otherModifier_reported() {
        assertTrue(problems("public static int area(int);").get(0).contains("missing or different"));
    }

    @Test
    void problems_moreExceptionsThanListed_reported() {
        assertEquals(1, problems("public void read();").size());
    }
}
