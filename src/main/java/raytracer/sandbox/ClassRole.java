package raytracer.sandbox;

import java.util.function.Predicate;

/**
 * What becomes of a class a submission carries: an impl class and a helper of its own are the
 * submission's; a copy of the course's framework, or a class in one of the tool's own packages or with
 * the name of one of its classes, is left out, and the tool's class is used in its place.
 */
public enum ClassRole {
    /** One of the course's impl classes: the student's work. */
    IMPL,
    /** A helper of the submission's own, in a package of the course's API or one the tool does not have. */
    OWN,
    /** A copy of a class of the course's framework, which the course hands out written. */
    FRAMEWORK_COPY,
    /** A class with a name of the tool's, or in a package of the tool's that is not the course's. */
    TOOL_CLASH;

    /**
     * The role of a class a submission holds.
     *
     * @param toolHas whether the tool has a class or a package by that name (a package as "pkg/")
     */
    public static ClassRole of(final String className, final Predicate<String> toolHas) {
        if (CourseLayout.isImpl(className))
            return IMPL;
        if (CourseLayout.isFramework(className))
            return FRAMEWORK_COPY;
        final String pkg = CourseLayout.packageOf(className);
        if (toolHas.test(className) || pkg.startsWith("raytracer") && !CourseLayout.PACKAGES.contains(pkg)
                && toolHas.test(pkg.replace('.', '/') + "/"))
            return TOOL_CLASH;
        return OWN;
    }

    /** Whether the submission's class is loaded, rather than the tool's. */
    public boolean fromSubmission() {
        return this == IMPL || this == OWN;
    }

    /**
     * Whether the tool, through the given loader, has the class ("raytracer.engine.Shapes") or the package
     * ("raytracer/engine/", which every package of the tool declares with a package-info).
     */
    public static boolean toolHas(final ClassLoader tool, final String nameOrPackage) {
        final String resource = nameOrPackage.endsWith("/") ? nameOrPackage + "package-info.class"
                : nameOrPackage.replace('.', '/') + ".class";
        return tool.getResource(resource) != null;
    }
}
