package raytracer.check.course;

import java.lang.reflect.Method;

import raytracer.core.def.BVH;

/**
 * The course's two editions of {@code BVHBase}, told apart by what the BVH on the class path
 * declares: 2015–2021 asks for {@code calculateMinMax()}, 2023–2024 for
 * {@code calculateMaxOfMinPoints()}. A BVH that declares both (the project's) or neither is held to
 * both.
 */
public enum Edition {
    EDITION_2015("2015–2021", "calculateMinMax"), EDITION_2023("2023–2024", "calculateMaxOfMinPoints"),
    BOTH("both editions", null);

    private final String years;
    /** The method only this edition asks for. */
    private final String method;

    Edition(final String years, final String method) {
        this.years = years;
        this.method = method;
    }

    /** The edition of the BVH this JVM loads; both, where there is no BVH to tell. */
    public static Edition ofBvh() {
        try {
            return of(BVH.class);
        } catch (final NoClassDefFoundError e) {
            return BOTH;
        }
    }

    static Edition of(final Class<?> bvh) {
        final boolean minMax = declares(bvh, EDITION_2015.method), maxOfMins = declares(bvh, EDITION_2023.method);
        return minMax == maxOfMins ? BOTH : minMax ? EDITION_2015 : EDITION_2023;
    }

    private static boolean declares(final Class<?> c, final String name) {
        for (final Method m : c.getDeclaredMethods())
            if (m.getName().equals(name) && m.getParameterCount() == 0)
                return true;
        return false;
    }

    public String years() {
        return years;
    }

    /** Whether this edition asks for the member (a line of the API list, without its semicolon) of the class. */
    boolean requires(final String className, final String member) {
        if (!isBvh(className))
            return true;
        for (final Edition other : values())
            if (other != this && other.method != null && this != BOTH && member.contains(" " + other.method + "("))
                return false;
        return true;
    }

    /** Whether the member may be declared abstract instead (the edition's own method in a copy of its BVHBase). */
    boolean mayBeAbstract(final String className, final String member) {
        return className.equals("raytracer.core.def.BVHBase") && method != null && member.contains(" " + method + "(");
    }

    private static boolean isBvh(final String className) {
        return className.equals("raytracer.core.def.BVH") || className.equals("raytracer.core.def.BVHBase");
    }
}
