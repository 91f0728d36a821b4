package raytracer.scene;

import static org.junit.jupiter.api.Assertions.assertArrayEquals;
import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;
import static org.junit.jupiter.api.Assumptions.assumeTrue;

import java.nio.file.Files;
import java.nio.file.Path;

import org.junit.jupiter.api.Tag;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.params.ParameterizedTest;
import org.junit.jupiter.params.provider.CsvSource;
import org.junit.jupiter.params.provider.EnumSource;

import raytracer.core.Renderer;
import raytracer.geom.BBox;
import raytracer.image.ImageDiff;
import raytracer.image.Png;
import raytracer.math.Vec3;
import raytracer.render.TileRenderer;

@Tag("project")
class CourseSceneTest {

    private static final Path BUNNY = Path.of("../shared/data/bunny.obj");
    private static final Path REFERENCE = Path.of("../shared/reference/course-reference-640x480.png");

    private static int[] render(final String model, final int width, final int height, final int threads)
            throws Exception {
        return render(model, width, height, threads, CourseScene.ModelForm.COURSE_BVH, Renderer.Engine.COMPILED);
    }

    private static int[] render(final String model, final int width, final int height, final int threads,
            final CourseScene.ModelForm form, final Renderer.Engine engine) throws Exception {
        final CourseScene scene = CourseScene.build(model, width, height, Vec3.ZERO, form);
        return TileRenderer.render(new Renderer(scene.scene(), width, height, CourseScene.SUPERSAMPLE, engine), width,
                height, threads);
    }

    @ParameterizedTest
    @CsvSource({ "COURSE_BVH, COURSE", "COURSE_BVH, COMPILED", "MESH, COMPILED" })
    void render_withCourseBunny_reproducesTheCoursePicture(final CourseScene.ModelForm form,
            final Renderer.Engine engine) throws Exception {
        assumeTrue(Files.exists(BUNNY) && Files.exists(REFERENCE),
                "skipped: the course data " + BUNNY + " and " + REFERENCE + " are absent");
        final int[] size = new int[2];
        final int[] reference = Png.read(REFERENCE, size);
        assertEquals(CourseScene.WIDTH, size[0]);
        assertEquals(CourseScene.HEIGHT, size[1]);

        final ImageDiff diff = ImageDiff.of(
                render(BUNNY.toString(), CourseScene.WIDTH, CourseScene.HEIGHT, 2, form, engine), reference);

        assertTrue(diff.rmse() <= 1.5, "RMSE " + diff.rmse());
        assertTrue(diff.fractionOver(8) <= 0.001, "pixels off by more than 8 levels: " + diff.fractionOver(8));
    }

    @Test
    void render_compiledEngineAndMesh_areTheCoursePathsPixels() throws Exception {
        final int[] course = render(null, CourseScene.WIDTH, CourseScene.HEIGHT, 2, CourseScene.ModelForm.COURSE_BVH,
                Renderer.Engine.COURSE);

        assertArrayEquals(course, render(null, CourseScene.WIDTH, CourseScene.HEIGHT, 2, CourseScene.ModelForm.COURSE_BVH,
                Renderer.Engine.COMPILED), "the compiled engine");
        assertArrayEquals(course, render(null, CourseScene.WIDTH, CourseScene.HEIGHT, 2, CourseScene.ModelForm.MESH,
                Renderer.Engine.COMPILED), "the model as one mesh");
    }

    @Test
    void render_threadCount_doesNotChangeThePicture() throws Exception {
        assertArrayEquals(render(null, 160, 120, 1), render(null, 160, 120, 2));
    }

    @ParameterizedTest
    @EnumSource(CourseScene.ModelForm.class)
    void build_bundledModel_sitsWhereTheBunnySits(final CourseScene.ModelForm form) throws Exception {
        final CourseScene scene = CourseScene.build(ModelSource.bundled(), CourseScene.WIDTH, CourseScene.HEIGHT, Vec3.ZERO, form);
        final BBox box = scene.modelBounds();

        // The bunny, scaled by 25 and moved by (−3, 0, 0), spans about x −5.4 … −1.5, y 0.8 … 4.7.
        assertEquals(-5.35, box.getMin().x(), 0.05);
        assertEquals(-1.47, box.getMax().x(), 0.05);
        assertEquals(0.83, box.getMin().y(), 0.05);
        assertEquals(4.67, box.getMax().y(), 0.05);
        assertTrue(scene.modelTriangles() >= 2000 && scene.modelTriangles() <= 10_000);
    }

    @Test
    void models_pebble_matchesTheShippedFile() throws Exception {
        final Path shipped = Path.of(CourseScene.BUNDLED_MODEL);
        final java.io.StringWriter generated = new java.io.StringWriter();

        raytracer.obj.ObjWriter.write(Models.pebble(), Models.PEBBLE_HEADER, generated);

        assertEquals(Files.readString(shipped), generated.toString(),
                "scenes/pebble.obj is stale: regenerate it with raytracer.scene.Models");
    }
}
