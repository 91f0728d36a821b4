package raytracer.mesh;

import java.io.BufferedReader;
import java.io.IOException;
import java.io.InputStream;
import java.io.InputStreamReader;
import java.io.UncheckedIOException;
import java.nio.charset.StandardCharsets;
import java.util.Arrays;

/**
 * Reads the geometry of a Wavefront OBJ file: {@code v x y z} vertices and {@code f} faces. Face
 * corners may be written {@code v}, {@code v/vt}, {@code v//vn} or {@code v/vt/vn}; only the vertex
 * index is used, 1-based or negative (relative to the vertices so far). Polygons with more than three
 * corners are split into a fan. Comments and all other statements are ignored.
 *
 * <p>The whole input is read before anything is returned, so a broken file yields an
 * {@link ObjSyntaxException} (naming the input, the line and its text) and no partial mesh.
 */
public final class ObjParser {

    private final String source;
    private float[] vertices = new float[3 * 1024];
    private int vertexValues;
    private int[] triangles = new int[3 * 2048];
    private int triangleValues;
    private int[] polygon = new int[8];

    private ObjParser(final String source) {
        this.source = source;
    }

    /**
     * Parses the OBJ text of the stream, transforming each vertex v to v·scale + translate.
     *
     * @param source the input's name for messages: its file name, or "stream"
     */
    public static TriangleMesh parse(final InputStream in, final String source, final float scale,
            final float tx, final float ty, final float tz) {
        final ObjParser parser = new ObjParser(source);
        try (BufferedReader reader = new BufferedReader(new InputStreamReader(in, StandardCharsets.UTF_8),
                1 << 16)) {
            String text;
            int line = 0;
            while ((text = reader.readLine()) != null)
                parser.parseLine(text, ++line, scale, tx, ty, tz);
        } catch (final IOException e) {
            throw new UncheckedIOException(source + ": cannot be read: " + e.getMessage(), e);
        }
        return new TriangleMesh(Arrays.copyOf(parser.vertices, parser.vertexValues),
                Arrays.copyOf(parser.triangles, parser.triangleValues));
    }

    private void parseLine(final String text, final int line, final float scale, final float tx,
            final float ty, final float tz) {
        final Tokens tokens = new Tokens(text);
        final String keyword = tokens.next();
        if (keyword == null || keyword.startsWith("#"))
            return;
        if (keyword.equals("v")) {
            final float x = number(tokens, text, line) * scale + tx;
            final float y = number(tokens, text, line) * scale + ty;
            final float z = number(tokens, text, line) * scale + tz;
            if (!(Float.isFinite(x) && Float.isFinite(y) && Float.isFinite(z)))
                throw new ObjSyntaxException(source, line, "the vertex is beyond float range after scaling by "
                        + scale, text);
            addVertex(x, y, z);
        } else if (keyword.equals("f")) {
            int corners = 0;
            for (String corner = tokens.next(); corner != null && !corner.startsWith("#"); corner = tokens.next()) {
                if (corners == polygon.length)
                    polygon = Arrays.copyOf(polygon, 2 * corners);
                polygon[corners++] = vertexIndex(corner, text, line);
            }
            if (corners < 3)
                throw new ObjSyntaxException(source, line, "a face needs at least 3 vertices, found " + corners,
                        text);
            for (int k = 1; k + 1 < corners; k++)
                addTriangle(polygon[0], polygon[k], polygon[k + 1]);
        }
    }

    private float number(final Tokens tokens, final String text, final int line) {
        final String token = tokens.next();
        if (token == null || token.startsWith("#"))
            throw new ObjSyntaxException(source, line, "a vertex needs 3 coordinates", text);
        final float value;
        try {
            value = Float.parseFloat(token);
        } catch (final NumberFormatException e) {
            throw new ObjSyntaxException(source, line, "\"" + token + "\" is not a number", text);
        }
        if (!Float.isFinite(value))
            throw new ObjSyntaxException(source, line, "\"" + token + "\" is not a finite coordinate", text);
        return value;
    }

    /** The 0-based vertex index of a face corner such as "7", "7/2", "7//3" or "-1". */
    private int vertexIndex(final String corner, final String text, final int line) {
        final int slash = corner.indexOf('/');
        final String digits = slash < 0 ? corner : corner.substring(0, slash);
        final int index;
        try {
            index = Integer.parseInt(digits);
        } catch (final NumberFormatException e) {
            throw new ObjSyntaxException(source, line, "\"" + corner + "\" is not a vertex index", text);
        }
        final int count = vertexValues / 3;
        final int resolved = index > 0 ? index - 1 : count + index;
        if (index == 0 || resolved < 0 || resolved >= count)
            throw new ObjSyntaxException(source, line, "vertex index " + index + " does not name one of the "
                    + count + " vertices defined so far", text);
        return resolved;
    }

    private void addVertex(final float x, final float y, final float z) {
        if (vertexValues + 3 > vertices.length)
            vertices = Arrays.copyOf(vertices, 2 * vertices.length);
        vertices[vertexValues++] = x;
        vertices[vertexValues++] = y;
        vertices[vertexValues++] = z;
    }

    private void addTriangle(final int a, final int b, final int c) {
        if (triangleValues + 3 > triangles.length)
            triangles = Arrays.copyOf(triangles, 2 * triangles.length);
        triangles[triangleValues++] = a;
        triangles[triangleValues++] = b;
        triangles[triangleValues++] = c;
    }

    /** Splits a line at blanks (spaces, tabs and other control characters). */
    private static final class Tokens {
        private final String text;
        private int pos;

        Tokens(final String text) {
            this.text = text;
        }

        String next() {
            final int n = text.length();
            while (pos < n && text.charAt(pos) <= ' ')
                pos++;
            if (pos == n)
                return null;
            final int start = pos;
            while (pos < n && text.charAt(pos) > ' ')
                pos++;
            return text.substring(start, pos);
        }
    }
}
