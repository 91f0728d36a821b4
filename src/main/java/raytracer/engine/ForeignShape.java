package raytracer.engine;

/**
 * A shape the engine cannot copy into its arrays (an object of a class it does not know): searched
 * through this callback, in the same order and with the same tie rule as the compiled shapes.
 */
public interface ForeignShape {

    /**
     * The distance of this shape's hit along the query's ray in [tmin, tmax], or NaN; a hit may
     * {@link Query#offer} a description of itself, which the query keeps if the hit is the nearest.
     */
    float hit(Query query, float tmin, float tmax);
}
