package raytracer.scene.file;

import static org.junit.jupiter.api.Assertions.assertEquals;

import java.util.List;

import org.junit.jupiter.api.Tag;
import org.junit.jupiter.api.Test;

@Tag("project")
class NearestTest {

    private static final List<String> KEYS = List.of("file", "fit", "generate", "model", "rotate", "scale", "smooth",
            "translate", "two-sided");

    @Test
    void suggestion_oneLetterMissing_namesTheKey() {
        assertEquals(" (did you mean smooth?)", Nearest.suggestion("smoth", KEYS));
    }

    @Test
    void suggestion_neighboursSwapped_countAsOneMistake() {
        assertEquals(" (did you mean height?)", Nearest.suggestion("heigth", List.of("height", "width")));
    }

    @Test
    void suggestion_otherCase_namesTheKey() {
        assertEquals(" (did you mean scale?)", Nearest.suggestion("Scale", KEYS));
    }

    @Test
    void suggestion_anotherWord_suggestsNothing() {
        assertEquals("", Nearest.suggestion("colour", KEYS));
    }

    @Test
    void suggestion_shortWordTwoEditsAway_suggestsNothing() {
        assertEquals("", Nearest.suggestion("mdl", KEYS));
    }

    @Test
    void distance_countsInsertionsReplacementsAndSwaps() {
        assertEquals(3, Nearest.distance("kitten", "sitting"));
        assertEquals(1, Nearest.distance("ab", "ba"));
        assertEquals(0, Nearest.distance("", ""));
    }
}
