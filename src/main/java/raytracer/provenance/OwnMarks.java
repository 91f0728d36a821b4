package raytracer.provenance;

/**
 * {@link Own#is(Class)} per class, worked out once: the course's searches ask it for every object
 * they try, and the reflection behind it costs more than the test.
 */
final class OwnMarks {

    static final ClassValue<Boolean> OWN = new ClassValue<>() {
        @Override
        protected Boolean computeValue(final Class<?> c) {
            for (Class<?> s = c; s != null && !s.getName().startsWith("java."); s = s.getSuperclass())
                if (!declares(s))
                    return false;
            return true;
        }
    };

    private OwnMarks() {
    }

    /** Whether the class declares the mark itself, directly or through an interface that extends it. */
    private static boolean declares(final Class<?> c) {
        for (final Class<?> i : c.getInterfaces())
            if (Own.class.isAssignableFrom(i))
                return true;
        return false;
    }
}
