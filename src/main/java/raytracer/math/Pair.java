package raytracer.math;

import java.util.Objects;

/** An immutable pair of values. */
public class Pair<T, U> {

    public final T a;
    public final U b;

    public Pair(final T a, final U b) {
        this.a = a;
        this.b = b;
    }

    @Override
    public int hashCode() {
        return 31 * Objects.hashCode(a) + Objects.hashCode(b);
    }

    @Override
    public boolean equals(final Object obj) {
        if (!(obj instanceof Pair))
            return false;
        final Pair<?, ?> o = (Pair<?, ?>) obj;
        return Objects.equals(a, o.a) && Objects.equals(b, o.b);
    }

    @Override
    public String toString() {
        return "(" + a + ", " + b + ")";
    }
}
