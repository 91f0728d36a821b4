package raytracer.provenance;

import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.util.ArrayList;

import org.junit.jupiter.api.Tag;
import org.junit.jupiter.api.Test;

import raytracer.core.def.BVH;
import raytracer.core.def.SimpleAccelerator;
import raytracer.core.def.StandardScene;

@Tag("project")
class OwnTest {

    /** A class of someone else's, as a student's copy of a framework class is. */
    static class Foreign {
    }

    static final class OwnOverForeign extends Foreign implements Own {
    }

    static final class OwnOverOwn implements Own {
    }

    static final class ListOfOwn extends ArrayList<Object> implements Own {
        private static final long serialVersionUID = 1;
    }

    static final class SubclassOfOwn extends SimpleAccelerator {
    }

    @Test
    void is_projectClassesOverTheFrameworksClasses_true() {
        assertTrue(Own.is(new SimpleAccelerator()));
        assertTrue(Own.is(new BVH()));
        assertTrue(Own.is(StandardScene.class));
    }

    @Test
    void is_markedClassOverAForeignSuperclass_false() {
        assertFalse(Own.is(new OwnOverForeign()));
    }

    @Test
    void is_markedClassOverTheJdksClasses_true() {
        assertTrue(Own.is(new OwnOverOwn()));
        assertTrue(Own.is(new ListOfOwn()));
    }

    @Test
    void is_unmarkedSubclassOfAnOwnClass_false() {
        assertFalse(Own.is(new SubclassOfOwn()));
    }

    @Test
    void is_null_false() {
        assertFalse(Own.is((Object) null));
    }
}
