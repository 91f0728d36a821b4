package raytracer.check.course;

import java.util.ArrayList;
import java.util.List;

/**
 * One check per package of the course API: are all its classes and members there, as listed? The
 * BVH is held to the edition it is written for ({@link Edition}).
 */
final class ApiChecks {

    private ApiChecks() {
    }

    static List<Check> all() {
        final List<String> packages = new ArrayList<>();
        for (final ApiSignatures.Declared c : ApiSignatures.bundled())
            if (!packages.contains(c.packageName()))
                packages.add(c.packageName());
        packages.sort(null);
        final List<Check> checks = new ArrayList<>();
        for (final String p : packages)
            checks.add(new Check(Catalog.API, p, Basis.course(Catalog.API_CITATION), setup -> inPackage(p)));
        return checks;
    }

    private static Verdict inPackage(final String name) {
        int classes = 0, members = 0;
        final List<String> problems = new ArrayList<>();
        final Edition edition = name.equals("raytracer.core.def") ? Edition.ofBvh() : Edition.BOTH;
        for (final ApiSignatures.Declared c : ApiSignatures.bundled()) {
            if (!c.packageName().equals(name))
                continue;
            classes++;
            members += c.members().size();
            problems.addAll(c.problems(edition));
        }
        final String size = classes + " classes, " + members + " members"
                + (edition == Edition.BOTH ? "" : ", BVH of the " + edition.years() + " edition");
        final Verdict v = problems.isEmpty() ? Verdict.pass(size)
                : Verdict.fail(problems.size() + (problems.size() == 1 ? " problem in " : " problems in ") + size + ": "
                        + String.join("; ", problems));
        return v.with("classes", classes).with("members", members).with("problems", problems.size());
    }
}
