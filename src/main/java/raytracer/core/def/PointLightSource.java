package raytracer.core.def;

import raytracer.core.LightSource;
import raytracer.math.Color;
import raytracer.math.Point;
import raytracer.provenance.Own;

/**
 * A light of one colour at one point. As in the course, either may be null (using it then fails),
 * and two lights are equal only when they are the same object.
 */
public class PointLightSource implements LightSource, Own {

    private final Point location;
    private final Color color;

    public PointLightSource(final Point location, final Color color) {
        this.location = location;
        this.color = color;
    }

    @Override
    public Point getLocation() {
        return location;
    }

    @Override
    public Color getColor() {
        return color;
    }

    /** The course's hash: identity, location and colour combined. */
    @Override
    public int hashCode() {
        return super.hashCode() ^ location.hashCode() ^ color.hashCode();
    }

    /** The course's equality: the same light (whose colour then equals its own). */
    @Override
    public boolean equals(final Object obj) {
        return obj instanceof PointLightSource && super.equals(obj) && ((PointLightSource) obj).color.equals(color);
    }

    @Override
    public String toString() {
        return "PointLightSource[" + location + ", " + color + "]";
    }
}
