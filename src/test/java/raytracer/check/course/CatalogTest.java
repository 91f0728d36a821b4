package raytracer.check.course;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.util.HashSet;
import java.util.List;

import org.junit.jupiter.api.Tag;
import org.junit.jupiter.api.Test;

import raytracer.check.course.Check.Need;

@Tag("project")
class CatalogTest {

    @Test
    void all_namesAreUniqueAndWithoutSpaces() {
        final List<String> names = Catalog.all().stream().map(Check::name).toList();

        assertEquals(names.size(), new HashSet<>(names).size(), names.toString());
        assertTrue(names.stream().noneMatch(n -> n.contains(" ")), names.toString());
    }

    @Test
    void all_timedChecksAreTheSpeedSection() {
        for (final Check c : Catalog.all())
            assertEquals(c.section().equals(Catalog.SPEED), c.needs(Need.TIMED), c.name());
    }

    @Test
    void all_aCheckComparedWithTheExpectedPictureNeedsTheModel() {
        for (final Check c : Catalog.all())
            assertTrue(!c.needs(Need.EXPECTED_PICTURE) || c.needs(Need.MODEL), c.name());
    }
}
