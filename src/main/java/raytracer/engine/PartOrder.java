package raytracer.engine;

import java.util.function.Supplier;

/**
 * The order in which a source's parts win ties, where it is not their numbering: computed when a
 * search first needs it (ties within one source are rare), then kept.
 */
public final class PartOrder {

    private final Supplier<int[]> ranks;
    private volatile int[] computed;

    /** @param ranks gives each part's rank (a permutation of the part numbers); the lower wins */
    public PartOrder(final Supplier<int[]> ranks) {
        this.ranks = ranks;
    }

    int rank(final int part) {
        int[] r = computed;
        if (r == null) {
            synchronized (this) {
                if (computed == null)
                    computed = ranks.get();
                r = computed;
            }
        }
        return r[part];
    }
}
