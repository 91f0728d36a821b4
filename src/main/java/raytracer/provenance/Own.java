package raytracer.provenance;

/**
 * Marks a class this project wrote. Where the class path also holds a user's class of the same name
 * (a student's impl folder, a copy of the course's framework), the JVM loads that one, and it does
 * not carry the mark. So whatever replaces a class's own code with the project's (the scene
 * compiler, which translates objects into the engine's numbers; the course scene, which reads its
 * model with the project's parser) does so only for objects whose class declares this mark itself,
 * directly or through an interface that extends it, and whose superclasses, up to the JDK's, declare
 * it too. A subclass does not count: it may behave differently; nor does a class of the project's
 * whose superclass the class path replaced (a student's copy of {@code StandardScene} under the
 * project's scene of a scene file).
 */
public interface Own {

    /** Whether o's class is one of this project's own (see above); false for null. */
    static boolean is(final Object o) {
        return o != null && is(o.getClass());
    }

    /** Whether the class and each of its superclasses but the JDK's declare the mark (see above). */
    static boolean is(final Class<?> c) {
        return OwnMarks.OWN.get(c);
    }
}
