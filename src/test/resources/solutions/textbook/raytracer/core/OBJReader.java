package raytracer.core;

import java.io.FileInputStream;
import java.io.FileNotFoundException;
import java.io.InputStream;
import java.util.ArrayList;
import java.util.List;
import java.util.Locale;
import java.util.Scanner;

import raytracer.core.def.Accelerator;
import raytracer.core.def.StandardObj;
import raytracer.geom.GeomFactory;
import raytracer.math.Point;
import raytracer.math.Vec3;

/** The course's OBJ reader as its text suggests: a Scanner in Locale.ENGLISH, v and f lines only. */
public class OBJReader {

    public static void read(final String filename, final Accelerator accelerator, final Shader shader,
            final float scale, final Vec3 translate) throws FileNotFoundException {
        if (filename == null || filename.isEmpty())
            throw new IllegalArgumentException("no file name");
        read(new FileInputStream(filename), accelerator, shader, scale, translate);
    }

    public static void read(final InputStream in, final Accelerator accelerator, final Shader shader,
            final float scale, final Vec3 translate) throws FileNotFoundException {
        if (in == null || accelerator == null || shader == null || translate == null || !translate.isFinite()
                || Float.isNaN(scale) || Float.isInfinite(scale))
            throw new IllegalArgumentException("bad arguments");
        final List<Point> vertices = new ArrayList<>();
        try (Scanner lines = new Scanner(in)) {
            while (lines.hasNextLine()) {
                final Scanner line = new Scanner(lines.nextLine());
                line.useLocale(Locale.ENGLISH);
                if (!line.hasNext())
                    continue;
                final String kind = line.next();
                if (kind.equals("v")) {
                    final float x = line.nextFloat(), y = line.nextFloat(), z = line.nextFloat();
                    vertices.add(new Point(x, y, z).scale(scale).add(translate));
                } else if (kind.equals("f")) {
                    final Point a = vertices.get(line.nextInt() - 1), b = vertices.get(line.nextInt() - 1),
                            c = vertices.get(line.nextInt() - 1);
                    accelerator.add(new StandardObj(GeomFactory.createTriangle(a, b, c), shader));
                }
            }
        }
    }
}
