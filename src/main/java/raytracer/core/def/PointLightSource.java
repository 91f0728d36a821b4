package raytracer.core.def;

import raytracer.core.LightSource;
import raytracer.math.Color;
import raytracer.math.Point;

/** A light of one colour at one point. */
public class PointLightSource implements LightSource {

    private final Point location;
    private final Color color;

    public PointLightSource(final Point location, final Color color) {
        if (location == null || color == null)
            throw new IllegalArgumentException("a point light needs a location and a colour, got "
                    + location + " and " + color);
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

    @Override
    public int hashCode() {
        return 31 * location.hashCode() + color.hashCode();
    }

    @Override
    public boolean equals(final Object obj) {
        if (!(obj instanceof PointLightSource))
            return false;
        final PointLightSource o = (PointLightSource) obj;
        return location.equals(o.location) && color.equals(o.color);
    }

    @Override
    public String toString() {
        return "PointLightSource[" + location + ", " + color + "]";
    }
}
