package raytracer.check.course;

import java.nio.file.Path;
import java.util.ArrayList;
import java.util.LinkedHashMap;
import java.util.List;
import java.util.Map;

/** Every check, in the report's order, by section. */
public final class Catalog {

    public static final String API = "api", BEHAVIOUR = "behaviour", ROBUSTNESS = "robustness",
            FIDELITY = "fidelity", SPEED = "speed";
    /** The sections, in the report's order. */
    public static final List<String> SECTIONS = List.of(API, BEHAVIOUR, ROBUSTNESS, FIDELITY, SPEED);
    /** What the API checks rest on. */
    static final String API_CITATION = CourseText.API;
    /** The fidelity check: the course scene rendered, for the parent to compare with a picture. */
    public static final String PICTURE = "course-scene";
    /** The speed checks that read the large OBJ the parent writes. */
    public static final String READ_LARGE = "read-200k", BUILD_LARGE = "build-200k";
    /** The speed check that renders the course scene, which needs a model as the picture does. */
    public static final String RENDER = "render-warm-" + CourseSceneChecks.SPEED_WIDTH + "x"
            + CourseSceneChecks.SPEED_HEIGHT;

    private Catalog() {
    }

    public static List<Check> all() {
        final List<Check> all = new ArrayList<>(ApiChecks.all());
        all.addAll(BehaviourChecks.all());
        all.addAll(RobustnessChecks.all());
        all.addAll(CourseSceneChecks.fidelity());
        all.addAll(CourseSceneChecks.speed());
        return all;
    }

    /** The time scale of the named check ({@link Check#timeScale}); one for a name no check has. */
    public static double timeScale(final String name) {
        final Check c = byName().get(name);
        return c == null ? 1 : c.timeScale();
    }

    static Map<String, Check> byName() {
        final Map<String, Check> byName = new LinkedHashMap<>();
        for (final Check c : all())
            byName.put(c.name(), c);
        return byName;
    }

    /** Where the fidelity check leaves its picture in the work directory. */
    public static Path picture(final Path work) {
        return CourseSceneChecks.picturePath(work);
    }
}
