package raytracer.scene;

import static org.junit.jupiter.api.Assertions.assertTrue;

import org.junit.jupiter.api.Tag;
import org.junit.jupiter.api.Test;

import raytracer.core.Renderer;
import raytracer.image.ImageDiff;
import raytracer.math.Vec3;
import raytracer.render.TileRenderer;

/** The course scene renders the same wherever it is placed in the world. */
@Tag("project")
class TranslationInvarianceTest {

    private static int[] render(final Vec3 offset) throws Exception {
        final CourseScene scene = CourseScene.build((String) null, CourseScene.WIDTH, CourseScene.HEIGHT, offset,
                CourseScene.ModelForm.COURSE_BVH);
        return TileRenderer.render(new Renderer(scene.scene(), CourseScene.WIDTH, CourseScene.HEIGHT,
                CourseScene.SUPERSAMPLE), CourseScene.WIDTH, CourseScene.HEIGHT, 2);
    }

    @Test
    void render_translatedByTenThousand_matchesTheOriginal() throws Exception {
        final ImageDiff diff = ImageDiff.of(render(Vec3.ZERO), render(new Vec3(1e4f, 1e4f, 1e4f)));

        assertTrue(diff.rmse() <= 2, "RMSE " + diff.rmse());
    }
}
