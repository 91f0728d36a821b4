package raytracer.check.course;

import java.awt.image.BufferedImage;
import java.io.FileNotFoundException;
import java.nio.file.Path;
import java.util.List;
import java.util.Set;
import java.util.Locale;
import javax.imageio.ImageIO;

import raytracer.check.course.Check.Need;
import raytracer.core.OBJReader;
import raytracer.core.Scene;
import raytracer.core.def.SimpleAccelerator;
import raytracer.course.MainScene;
import raytracer.math.Color;
import raytracer.math.Vec3;
import raytracer.shade.SingleColor;

/**
 * The course's reference scene, built as the course's Main builds it (the model read by OBJReader
 * into a BVH) and rendered by {@link CourseRender}, for the fidelity check's picture and the speed
 * checks' times.
 */
final class CourseSceneChecks {

    /** The warm render's size: a quarter of the course's pixels keeps the run short. */
    static final int SPEED_WIDTH = 320, SPEED_HEIGHT = 240;

    private CourseSceneChecks() {
    }

    static List<Check> fidelity() {
        return List.of(new Check(Catalog.FIDELITY, Catalog.PICTURE, Basis.course(CourseText.PICTURE),
                Set.of(Need.MODEL, Need.EXPECTED_PICTURE), CourseSceneChecks::picture),
                new Check(Catalog.FIDELITY, "scene-twice", Basis.beyond("the course scene built and rendered twice in "
                        + "one program gives the same picture both times: the course's Main builds one scene, but "
                        + "tests and tools build many, and state kept from one (a static list) spoils the next"),
                        Set.of(Need.MODEL), CourseSceneChecks::sceneTwice));
    }

    static List<Check> speed() {
        final Basis beyond = Basis.beyond("time beside the project's own, measured the same way; the course asks "
                + "for no speed, and its scenes have 5,000 triangles, not 200,000");
        final String s = Catalog.SPEED;
        return List.of(new Check(s, Catalog.READ_LARGE, beyond, Set.of(Need.LARGE_OBJ, Need.TIMED),
                CourseSceneChecks::readLarge),
                new Check(s, Catalog.BUILD_LARGE, beyond, Set.of(Need.TIMED), setup -> BvhChecks.buildLarge()),
                new Check(s, Catalog.RENDER, beyond, Set.of(Need.MODEL, Need.TIMED), CourseSceneChecks::renderWarm));
    }

    /** The course's scene with the model in the bunny's place, for an image of the given aspect ratio. */
    static Scene build(final Path model, final int width, final int height) throws FileNotFoundException {
        return MainScene.build(model.toString(), width, height);
    }

    /** Renders the scene at the size the parent's reference has and leaves it in the work directory. */
    private static Verdict picture(final Setup setup) throws Exception {
        final int w = setup.width(), h = setup.height();
        final int[] rgb = CourseRender.render(build(setup.model(), w, h), w, h, 2);
        final BufferedImage image = new BufferedImage(w, h, BufferedImage.TYPE_INT_RGB);
        image.setRGB(0, 0, w, h, rgb, 0, w);
        ImageIO.write(image, "png", picturePath(setup.work()).toFile());
        return Verdict.pass("rendered " + w + "x" + h);
    }

    /** The scene built and rendered twice, small: the two pictures must be the same. */
    private static Verdict sceneTwice(final Setup setup) throws Exception {
        final int w = SPEED_WIDTH / 2, h = SPEED_HEIGHT / 2;
        final int[] first = CourseRender.render(build(setup.model(), w, h), w, h, 1);
        final int[] second = CourseRender.render(build(setup.model(), w, h), w, h, 1);
        int differ = 0;
        for (int i = 0; i < first.length; i++)
            if (first[i] != second[i])
                differ++;
        final String size = w + "x" + h;
        return (differ == 0 ? Verdict.pass("the second " + size + " picture is the first")
                : Verdict.fail(differ + " of " + first.length + " pixels of the second " + size + " picture differ from "
                        + "the first: the first scene left state behind (a static field?)"))
                .with("pixelsOff", differ).with("pixels", first.length);
    }

    /** Where the fidelity check leaves its picture for the parent. */
    static Path picturePath(final Path work) {
        return work.resolve(Catalog.PICTURE + ".png");
    }

    private static String seconds(final double s) {
        return String.format(Locale.ROOT, "%.2f s", s);
    }

    private static Verdict readLarge(final Setup setup) throws Exception {
        final long t0 = System.nanoTime();
        OBJReader.read(setup.largeObj().toString(), new SimpleAccelerator(), new SingleColor(Color.GRAY), 1, Vec3.ZERO);
        final double s = (System.nanoTime() - t0) / 1e9;
        return Verdict.timed(s, seconds(s));
    }

    /** A render after a smaller one, so that the JIT has compiled what the render runs. */
    private static Verdict renderWarm(final Setup setup) throws Exception {
        final Scene scene = build(setup.model(), SPEED_WIDTH, SPEED_HEIGHT);
        CourseRender.render(scene, SPEED_WIDTH / 2, SPEED_HEIGHT / 2, 2);
        final long t0 = System.nanoTime();
        CourseRender.render(scene, SPEED_WIDTH, SPEED_HEIGHT, 2);
        final double s = (System.nanoTime() - t0) / 1e9;
        return Verdict.timed(s, seconds(s));
    }
}
