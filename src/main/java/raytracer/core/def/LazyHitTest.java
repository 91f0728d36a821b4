package raytracer.core.def;

import raytracer.core.Hit;
import raytracer.core.Obj;

/** A hit whose test runs once, the first time {@link #hits()} is asked. */
public abstract class LazyHitTest implements Hit {

    private final Obj obj;
    private boolean calculated;
    private boolean hits;

    protected LazyHitTest(final Obj obj) {
        this.obj = obj;
    }

    /** Runs the intersection test; called at most once. */
    protected abstract boolean calculateHit();

    @Override
    public final boolean hits() {
        if (!calculated) {
            hits = calculateHit();
            calculated = true;
        }
        return hits;
    }

    @Override
    public final Obj get() {
        return obj;
    }
}
