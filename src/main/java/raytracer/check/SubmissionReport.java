package raytracer.check;

import java.nio.file.Path;
import java.util.List;
import java.util.Map;

/**
 * What check found of one submission: its checks' results when it was graded, or why it was not
 * (nothing of the course's in it, a file that cannot be read, not a submission at all, or the tool
 * failing on it), and what it held.
 */
public record SubmissionReport(String name, Outcome outcome, String problem, Facts facts, List<Result> results,
        double seconds, Checker.Pictures pictures) {

    /** How far grading got. */
    public enum Outcome {
        /** Its checks ran; the results say how they went. */
        GRADED("graded"),
        /** It holds none of the course's impl classes, as sources or compiled. */
        NOTHING_TO_GRADE("nothing to grade"),
        /** The file cannot be read (a broken jar, a zip that would unpack outside its folder). */
        UNREADABLE("unreadable"),
        /** Not a submission: a file that is no folder, jar or zip, or a hidden one. */
        SKIPPED("skipped"),
        /** The tool itself failed on it; the problem says how. */
        BROKE("tool error");

        private final String word;

        Outcome(final String word) {
            this.word = word;
        }

        public String word() {
            return word;
        }
    }

    /**
     * What the submission held: the course's impl classes it has, those it lacks, its copies of
     * framework classes and classes named like the tool's (both left out), its JUnit tests (left out),
     * the classes that did not compile with their first error, every compile error, the lines it
     * printed that imitated the check's own (ignored), and its model of the course scene.
     */
    public record Facts(List<String> impl, List<String> missing, List<String> frameworkCopies, List<String> toolClashes,
            List<String> testsLeftOut, Map<String, String> notCompiled, List<CompileError> compileErrors,
            List<String> forged, Path model) {

        public static final Facts NONE = new Facts(List.of(), List.of(), List.of(), List.of(), List.of(), Map.of(),
                List.of(), List.of(), null);

        static Facts of(final Submission s, final List<String> forged) {
            return new Facts(s.implClasses(), s.missing(), s.frameworkCopies(), s.toolClashes(), s.testsLeftOut(),
                    s.notCompiled(), s.compileErrors(), forged, s.model());
        }

        /** The facts of the project graded as itself: every impl class its own, nothing left out. */
        static Facts project(final List<String> forged) {
            return new Facts(List.of(), List.of(), List.of(), List.of(), List.of(), Map.of(), List.of(), forged, null);
        }
    }

    public SubmissionReport {
        results = List.copyOf(results);
    }

    /** Not graded, for the reason given. */
    public static SubmissionReport notGraded(final String name, final Outcome outcome, final String problem) {
        return new SubmissionReport(name, outcome, problem, Facts.NONE, List.of(), Double.NaN, Checker.Pictures.NONE);
    }

    public boolean graded() {
        return outcome == Outcome.GRADED;
    }

    /** 0 when it passed what counts, 1 when not or when it could not be graded; 0 for an entry that is no submission. */
    public int exitCode(final boolean strict) {
        return switch (outcome) {
            case GRADED -> CheckReport.exitCode(results, strict);
            case SKIPPED -> 0;
            default -> 1;
        };
    }

    /** The points its passed checks earn (none when it was not graded). */
    public double earned(final Map<String, Double> points) {
        return graded() ? CheckReport.earned(points, results) : 0;
    }
}
