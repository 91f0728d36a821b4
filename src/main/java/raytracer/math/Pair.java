package raytracer.math;

/** An immutable pair of values. */
public class Pair<T, U> {

    public final T a;
    public final U b;

    public Pair(final T a, final U b) {
        this.a = a;
        this.b = b;
    }

    /** The course's hash, a's and b's combined by exclusive or; like the course's, it needs both non-null. */
    @Override
    public int hashCode() {
        return a.hashCode() ^ b.hashCode();
    }

    /** Equal to a pair with equal parts; like the course's, it needs this pair's parts non-null. */
    @Override
    public boolean equals(final Object obj) {
        if (!(obj instanceof Pair))
            return false;
        final Pair<?, ?> o = (Pair<?, ?>) obj;
        return a.equals(o.a) && b.equals(o.b);
    }

    @Override
    public String toString() {
        return "(" + a + ", " + b + ")";
    }
}
