package raytracer.obj;

import java.io.FileNotFoundException;
import java.io.IOException;
import java.io.InputStream;
import java.io.UncheckedIOException;
import java.nio.charset.StandardCharsets;
import java.util.ArrayList;
import java.util.Arrays;
import java.util.Collections;
import java.util.HashMap;
import java.util.List;
import java.util.Locale;
import java.util.Map;
import java.util.Set;
import java.util.TreeMap;
import java.util.stream.Collectors;

import raytracer.mesh.TriangleMesh;

/**
 * Reads a Wavefront OBJ file as exporters write it: {@code v x y z} vertices and {@code f} faces,
 * {@code vn} normals for smooth shading, {@code vt u v} texture coordinates (checked: 1 to 3 finite
 * numbers; a missing v is 0, w is dropped), and which materials the faces use ({@code mtllib} and
 * {@code usemtl}, see {@link MaterialUse}; the material files themselves are read elsewhere);
 * everything else ({@code o g s l p}, unknown statements, comments) is ignored. Face corners may be
 * written {@code v}, {@code v/vt}, {@code v//vn} or {@code v/vt/vn}; the indices are used, 1-based
 * or negative (relative to those defined so far). Polygons with more than three corners are split into a fan; faces of zero
 * area are skipped and counted. A UTF-8 byte-order mark is skipped; lines may end in LF, CRLF or a
 * lone CR; fields may be separated by any blanks, a comment may follow a statement, and a
 * backslash at the end of a line (not a comment line) continues it on the next. Numbers are
 * decimal ({@code -1.5}, {@code 2e-3}); anything else in a number ({@code 1.#QNAN}, {@code 2.5f})
 * is an error, never a number cut short.
 *
 * <p>The whole input is read before anything is returned, so a broken file yields an
 * {@link ObjSyntaxException} (naming the input, the line and its text) and no partial mesh. The
 * parser works on the input's bytes and converts numbers itself, with exactly the results of
 * {@link Float#parseFloat}.
 */
public final class ObjParser {

    /**
     * What was read: the mesh, how many faces the file has, how many were skipped for having no area,
     * how many statements of each kind that carry something the renderer leaves out (lines, points,
     * unknown ones; not the mere grouping of o and g) were ignored, and the materials the triangles use.
     */
    public record Result(TriangleMesh mesh, int faces, int degenerateFaces, Map<String, Integer> ignored,
            MaterialUse materials) {

        public Result(final TriangleMesh mesh, final int faces, final int degenerateFaces) {
            this(mesh, faces, degenerateFaces, Map.of(), MaterialUse.none(mesh.triangleCount()));
        }

        /** The same file read, its mesh replaced by the same triangles placed elsewhere. */
        public Result placed(final TriangleMesh moved) {
            return new Result(moved, faces, degenerateFaces, ignored, materials);
        }

        /** "3 l, 12 p", or "" when nothing was ignored. */
        public String describeIgnored() {
            return counted(ignored);
        }
    }

    /** Counts by keyword as "3 l, 1,200 p": "" for none. */
    static String counted(final Map<String, Integer> counts) {
        return counts.entrySet().stream().map(e -> String.format(Locale.ROOT, "%,d %s", e.getValue(), e.getKey()))
                .collect(Collectors.joining(", "));
    }

    /** Statements that only group faces: nothing is lost when they are ignored. */
    private static final Set<String> GROUPING = Set.of("o", "g");

    private static final int MAX_TEXT = 80;
    private static final double[] POWERS = new double[23];

    static {
        double p = 1;
        for (int i = 0; i < POWERS.length; i++, p *= 10)
            POWERS[i] = p;
    }

    private final String source;
    private final byte[] in;
    private final float scale, tx, ty, tz;
    private int pos, line, statementLine, statementStart;
    private float[] vertices = new float[3 * 1024];
    private int vertexValues;
    private int[] triangles = new int[3 * 2048];
    private int triangleValues;
    private int[] polygon = new int[8], polygonNormals = new int[8], polygonTextures = new int[8];
    private float[] normals = new float[0];
    private int normalValues;
    private float[] textures = new float[0];
    private int textureValues;
    /** The ignored statements by keyword, in the order of the keywords' names. */
    private final Map<String, Integer> ignored = new TreeMap<>();
    private int[] cornerNormals = new int[3 * 2048], cornerTextures = new int[3 * 2048];
    private boolean anyCornerNormal, anyCornerTexture;
    private final List<MaterialUse.Named> libraries = new ArrayList<>(), materialNames = new ArrayList<>();
    private final Map<String, Integer> materialIndex = new HashMap<>();
    /** The material of the faces being read (an index into materialNames, −1 for none), and each triangle's. */
    private int material = -1;
    private int[] triangleMaterials = new int[2048];
    private int degenerate, faces;

    private ObjParser(final String source, final byte[] in, final float scale, final float tx, final float ty,
            final float tz) {
        this.source = source;
        this.in = in;
        this.scale = scale;
        this.tx = tx;
        this.ty = ty;
        this.tz = tz;
    }

    /**
     * Parses the OBJ text of the stream, transforming each vertex v to v·scale + translate.
     *
     * @param source the input's name for messages: its file name, or "stream"
     */
    public static TriangleMesh parse(final InputStream in, final String source, final float scale, final float tx,
            final float ty, final float tz) {
        return parsed(in, source, scale, tx, ty, tz).mesh();
    }

    /**
     * A model to render: as {@link #parse}, also reporting the faces skipped for having no area, and
     * rejecting an input without a face to render ("has no faces").
     */
    public static Result read(final InputStream in, final String source, final float scale, final float tx,
            final float ty, final float tz) {
        return withFaces(parsed(in, source, scale, tx, ty, tz), source);
    }

    /** Where an input comes from; opening it may find it missing. */
    public interface Input {
        InputStream open() throws FileNotFoundException;
    }

    /**
     * Opens, parses and closes the input (see {@link #parse}), each vertex v placed at v·scale + t;
     * with model true it must have a face to render (see {@link #read}).
     *
     * @throws FileNotFoundException if the input is missing or cannot be opened
     */
    public static Result read(final Input input, final String source, final boolean model, final float scale,
            final float tx, final float ty, final float tz) throws FileNotFoundException {
        final Result r;
        try (InputStream in = input.open()) {
            r = parsed(in, source, scale, tx, ty, tz);
        } catch (final FileNotFoundException e) {
            throw e;
        } catch (final IOException e) {
            throw new UncheckedIOException(source + ": cannot be read: " + e.getMessage(), e);
        }
        return model ? withFaces(r, source) : r;
    }

    private static Result withFaces(final Result r, final String source) {
        if (r.mesh().triangleCount() == 0)
            throw new ObjSyntaxException(source, r.degenerateFaces() == 0 ? "has no faces"
                    : "has no faces with an area (" + r.degenerateFaces() + " without)");
        return r;
    }

    private static Result parsed(final InputStream in, final String source, final float scale, final float tx,
            final float ty, final float tz) {
        final byte[] bytes;
        try {
            bytes = in.readAllBytes();
        } catch (final IOException e) {
            throw new UncheckedIOException(source + ": cannot be read: " + e.getMessage(), e);
        }
        endLonelyCarriageReturns(bytes);
        final ObjParser p = new ObjParser(source, bytes, scale, tx, ty, tz);
        p.parseAll();
        final float[] vertices = Arrays.copyOf(p.vertices, p.vertexValues);
        final int[] triangles = Arrays.copyOf(p.triangles, p.triangleValues);
        final int[] none = new int[0];
        final TriangleMesh mesh = new TriangleMesh(vertices, triangles,
                p.anyCornerNormal ? Arrays.copyOf(p.normals, p.normalValues) : new float[0],
                p.anyCornerNormal ? Arrays.copyOf(p.cornerNormals, p.triangleValues) : none,
                p.anyCornerTexture ? Arrays.copyOf(p.textures, p.textureValues) : new float[0],
                p.anyCornerTexture ? Arrays.copyOf(p.cornerTextures, p.triangleValues) : none);
        return new Result(mesh, p.faces, p.degenerate, Collections.unmodifiableMap(p.ignored),
                new MaterialUse(List.copyOf(p.libraries), List.copyOf(p.materialNames),
                        Arrays.copyOf(p.triangleMaterials, p.triangleValues / 3)));
    }

    /** A CR not followed by LF ends a line (old Mac files): it becomes LF, in place. */
    private static void endLonelyCarriageReturns(final byte[] in) {
        for (int i = 0; i < in.length; i++)
            if (in[i] == '\r' && (i + 1 == in.length || in[i + 1] != '\n'))
                in[i] = '\n';
    }

    private static final byte[] BYTE_ORDER_MARK = { (byte) 0xEF, (byte) 0xBB, (byte) 0xBF };

    private void parseAll() {
        line = 1;
        if (in.length >= 3 && in[0] == BYTE_ORDER_MARK[0] && in[1] == BYTE_ORDER_MARK[1] && in[2] == BYTE_ORDER_MARK[2])
            pos = 3;
        while (pos < in.length) {
            statementLine = line;
            statementStart = pos;
            skipBlanks();
            if (atEnd()) {
                nextLine();
                continue;
            }
            final byte first = in[pos];
            if (first == '#') {
                skipRestOfLine();
            } else if (first == 'v' && endsField(pos + 1)) {
                pos++;
                vertex();
            } else if (first == 'f' && endsField(pos + 1)) {
                pos++;
                face();
            } else if (first == 'v' && pos + 1 < in.length && in[pos + 1] == 'n' && endsField(pos + 2)) {
                pos += 2;
                normal();
            } else if (first == 'v' && pos + 1 < in.length && in[pos + 1] == 't' && endsField(pos + 2)) {
                pos += 2;
                textureCoordinate();
            } else {
                final String keyword = keyword();
                if (keyword.equals("mtllib")) {
                    pos += keyword.length();
                    libraries.add(new MaterialUse.Named(restOfStatement(), statementLine));
                } else if (keyword.equals("usemtl")) {
                    pos += keyword.length();
                    useMaterial(restOfStatement());
                } else {
                    if (!GROUPING.contains(keyword))
                        ignored.merge(keyword, 1, Integer::sum);
                    skipStatement();
                }
            }
            nextLine();
        }
    }

    /** The statement's first word, at most a few letters of it, without moving on. */
    private String keyword() {
        int end = pos;
        while (end < in.length && end - pos < 16 && in[end] > ' ')
            end++;
        return new String(in, pos, end - pos, StandardCharsets.ISO_8859_1);
    }

    private void vertex() {
        final float x = number() * scale + tx, y = number() * scale + ty, z = number() * scale + tz;
        if (!(Float.isFinite(x) && Float.isFinite(y) && Float.isFinite(z)))
            throw error("the vertex is beyond float range after scaling by " + scale);
        // A fourth coordinate (w) and anything after it are allowed and ignored.
        skipStatement();
        if (vertexValues + 3 > vertices.length)
            vertices = Arrays.copyOf(vertices, 2 * vertices.length);
        vertices[vertexValues++] = x;
        vertices[vertexValues++] = y;
        vertices[vertexValues++] = z;
    }

    /** A vertex normal: 3 finite numbers, turned with the scale's sign (a mirroring scale mirrors normals). */
    private void normal() {
        final int start = pos;
        numbers(3, 3, "a vertex normal needs 3 numbers");
        pos = start;
        final float sign = scale < 0 ? -1 : 1;
        final float x = number() * sign, y = number() * sign, z = number() * sign;
        skipStatement();
        if (normalValues + 3 > normals.length)
            normals = Arrays.copyOf(normals, Math.max(3 * 1024, 2 * normals.length));
        normals[normalValues++] = x;
        normals[normalValues++] = y;
        normals[normalValues++] = z;
    }

    /** A texture coordinate: u, and v (0 if missing); a third number (w) is checked and dropped. */
    private void textureCoordinate() {
        final int start = pos;
        numbers(1, 3, "a texture coordinate needs 1 to 3 numbers");
        final int end = pos;
        pos = start;
        final float u = number();
        skipBlanks();
        final float v = atEnd() ? 0 : number();
        pos = end;
        if (textureValues + 2 > textures.length)
            textures = Arrays.copyOf(textures, Math.max(2 * 1024, 2 * textures.length));
        textures[textureValues++] = u;
        textures[textureValues++] = v;
    }

    /** The faces from here on use the named material ({@code usemtl} without a name: none). */
    private void useMaterial(final String name) {
        if (name.isEmpty()) {
            material = -1;
            return;
        }
        final Integer known = materialIndex.get(name);
        if (known != null) {
            material = known;
            return;
        }
        material = materialNames.size();
        materialIndex.put(name, material);
        materialNames.add(new MaterialUse.Named(name, statementLine));
    }

    /** The statement's text after its keyword, without the blanks around it or a comment: a name. */
    private String restOfStatement() {
        skipBlanks();
        final int start = pos;
        int end = pos;
        while (!atEnd()) {
            if (!isBlank(pos))
                end = pos + 1;
            pos++;
        }
        skipRestOfLine();
        return new String(in, start, end - start, StandardCharsets.UTF_8);
    }

    /** A statement of min to max finite numbers, checked and dropped; problem says what is wrong otherwise. */
    private void numbers(final int min, final int max, final String problem) {
        int count = 0;
        while (true) {
            skipBlanks();
            if (atEnd())
                break;
            if (++count > max)
                throw error(problem + ", found more");
            number();
        }
        if (count < min)
            throw error(problem + ", found " + count);
    }

    private void face() {
        int corners = 0;
        while (true) {
            skipBlanks();
            if (atEnd())
                break;
            if (corners == polygon.length) {
                polygon = Arrays.copyOf(polygon, 2 * corners);
                polygonNormals = Arrays.copyOf(polygonNormals, 2 * corners);
                polygonTextures = Arrays.copyOf(polygonTextures, 2 * corners);
            }
            polygon[corners] = vertexIndex();
            polygonTextures[corners] = textureIndex;
            polygonNormals[corners++] = normalIndex;
        }
        if (corners < 3)
            throw error("a face needs at least 3 vertices, found " + corners);
        faces++;
        for (int k = 1; k + 1 < corners; k++)
            triangle(0, k, k + 1);
    }

    /** The triangle of polygon corners i, j, k. */
    private void triangle(final int i, final int j, final int k) {
        final int a = polygon[i], b = polygon[j], c = polygon[k];
        if (zeroArea(a, b, c)) {
            degenerate++;
            return;
        }
        if (triangleValues + 3 > triangles.length) {
            triangles = Arrays.copyOf(triangles, 2 * triangles.length);
            cornerNormals = Arrays.copyOf(cornerNormals, 2 * cornerNormals.length);
            cornerTextures = Arrays.copyOf(cornerTextures, 2 * cornerTextures.length);
            triangleMaterials = Arrays.copyOf(triangleMaterials, 2 * triangleMaterials.length);
        }
        triangleMaterials[triangleValues / 3] = material;
        corner(a, i);
        corner(b, j);
        corner(c, k);
    }

    /** The next triangle corner: vertex v, with the normal and texture coordinate of polygon corner i. */
    private void corner(final int v, final int i) {
        cornerNormals[triangleValues] = polygonNormals[i];
        cornerTextures[triangleValues] = polygonTextures[i];
        triangles[triangleValues++] = v;
    }

    /** Exactly: the cross product of float edges is computed in double without rounding to zero. */
    private boolean zeroArea(final int a, final int b, final int c) {
        final double ux = vertices[3 * b] - (double) vertices[3 * a], uy = vertices[3 * b + 1] - (double) vertices[3 * a + 1],
                uz = vertices[3 * b + 2] - (double) vertices[3 * a + 2];
        final double wx = vertices[3 * c] - (double) vertices[3 * a], wy = vertices[3 * c + 1] - (double) vertices[3 * a + 1],
                wz = vertices[3 * c + 2] - (double) vertices[3 * a + 2];
        return uy * wz - uz * wy == 0 && uz * wx - ux * wz == 0 && ux * wy - uy * wx == 0;
    }

    /** The 0-based vertex index of a face corner such as "7", "7/2", "7//3" or "-1". */
    private int vertexIndex() {
        final int start = pos;
        boolean negative = false;
        if (in[pos] == '-' || in[pos] == '+')
            negative = in[pos++] == '-';
        long value = 0;
        int digits = 0;
        while (pos < in.length && in[pos] >= '0' && in[pos] <= '9' && digits < 11) {
            value = 10 * value + (in[pos++] - '0');
            digits++;
        }
        final int end = pos;
        while (!endsField(pos))
            pos++;
        if (digits == 0 || digits == 11 || (end < pos && in[end] != '/'))
            throw error("\"" + text(start, pos) + "\" is not a vertex index");
        textureIndex = -1;
        normalIndex = normalIndexIn(start, end, pos);
        final long index = negative ? -value : value;
        final int count = vertexValues / 3;
        final long resolved = index > 0 ? index - 1 : count + index;
        if (index == 0 || resolved < 0 || resolved >= count)
            throw error("vertex index " + index + " does not name one of the " + count + " vertices defined so far");
        return (int) resolved;
    }

    /** The 0-based normal and texture indices of the corner just read (−1 for none), set by {@link #vertexIndex}. */
    private int normalIndex, textureIndex;

    /**
     * The normal index in the corner text [start, fieldEnd) whose vertex index ends at end ("v/vt/vn"
     * or "v//vn"; −1 for none), after reading the texture coordinate index ("v/vt", "v/vt/vn") into
     * {@link #textureIndex}.
     */
    private int normalIndexIn(final int start, final int end, final int fieldEnd) {
        if (end >= fieldEnd)
            return -1;
        int slash = end + 1;
        while (slash < fieldEnd && in[slash] != '/')
            slash++;
        if (slash > end + 1) {
            textureIndex = index(start, end + 1, slash, fieldEnd, textureValues / 2, "texture coordinate");
            anyCornerTexture = true;
        }
        if (slash >= fieldEnd - 1)
            return -1;
        anyCornerNormal = true;
        return index(start, slash + 1, fieldEnd, fieldEnd, normalValues / 3, "normal");
    }

    /** The 0-based index written at [from, to) of the corner [start, fieldEnd), checked against count defined. */
    private int index(final int start, final int from, final int to, final int fieldEnd, final int count,
            final String what) {
        boolean negative = false;
        int i = from;
        if (in[i] == '-' || in[i] == '+')
            negative = in[i++] == '-';
        long value = 0;
        int digits = 0;
        while (i < to && in[i] >= '0' && in[i] <= '9' && digits < 11) {
            value = 10 * value + (in[i++] - '0');
            digits++;
        }
        if (digits == 0 || digits == 11 || i != to)
            throw error("\"" + text(start, fieldEnd) + "\" is not a vertex index with a " + what + " index");
        final long index = negative ? -value : value;
        final long resolved = index > 0 ? index - 1 : count + index;
        if (index == 0 || resolved < 0 || resolved >= count)
            throw error(what + " index " + index + " does not name one of the " + count + " " + what + "s defined so far");
        return (int) resolved;
    }

    /** The next field as a float, exactly as {@link Float#parseFloat} reads it. */
    private float number() {
        skipBlanks();
        if (atEnd())
            throw error("a vertex needs 3 coordinates");
        final int start = pos;
        while (!endsField(pos))
            pos++;
        // A '#' right after the number is no comment but part of it, as in 1.#QNAN or 1.#INF.
        if (pos < in.length && in[pos] == '#') {
            while (pos < in.length && !isBlank(pos) && in[pos] != '\n')
                pos++;
            throw error("\"" + text(start, pos) + "\" is not a number");
        }
        final float fast = fastFloat(start, pos);
        if (fast == fast)
            return checkFinite(fast, start);
        final String token = text(start, pos);
        if (!decimal(start, pos))
            throw error("\"" + token + "\" is not a number");
        return checkFinite(Float.parseFloat(token), start);
    }

    /**
     * Whether in[start, end) is a decimal number: sign, digits with at most one point (at least one
     * digit), then perhaps an exponent. Float.parseFloat also takes forms no OBJ exporter means
     * (2.5f, 0x1p3, NaN, Infinity); they are not numbers here.
     */
    private boolean decimal(final int start, final int end) {
        int i = start;
        if (i < end && (in[i] == '-' || in[i] == '+'))
            i++;
        int digits = 0;
        boolean point = false;
        for (; i < end && (in[i] >= '0' && in[i] <= '9' || in[i] == '.' && !point); i++)
            if (in[i] == '.')
                point = true;
            else
                digits++;
        if (digits == 0)
            return false;
        if (i < end && (in[i] == 'e' || in[i] == 'E')) {
            i++;
            if (i < end && (in[i] == '-' || in[i] == '+'))
                i++;
            final int first = i;
            while (i < end && in[i] >= '0' && in[i] <= '9')
                i++;
            if (i == first)
                return false;
        }
        return i == end;
    }

    private float checkFinite(final float value, final int start) {
        if (!Float.isFinite(value))
            throw error("\"" + text(start, pos) + "\" is not a finite coordinate");
        return value;
    }

    /**
     * Decimal digits with optional sign, point and exponent, converted as m·10^e in double (exact for
     * m below 2⁵³ and |e| ≤ 22) and then to float; NaN whenever that could differ from
     * Float.parseFloat (other forms, more digits, or a double near a float rounding boundary).
     */
    private float fastFloat(final int start, final int end) {
        int i = start;
        boolean negative = false;
        if (i < end && (in[i] == '-' || in[i] == '+'))
            negative = in[i++] == '-';
        long mantissa = 0;
        int digits = 0, exponent = 0;
        boolean any = false;
        while (i < end && in[i] >= '0' && in[i] <= '9') {
            mantissa = 10 * mantissa + (in[i++] - '0');
            if (mantissa != 0 && ++digits > 17)
                return Float.NaN;
            any = true;
        }
        if (i < end && in[i] == '.') {
            i++;
            while (i < end && in[i] >= '0' && in[i] <= '9') {
                mantissa = 10 * mantissa + (in[i++] - '0');
                if (mantissa != 0 && ++digits > 17)
                    return Float.NaN;
                exponent--;
                any = true;
            }
        }
        if (!any)
            return Float.NaN;
        if (i < end && (in[i] == 'e' || in[i] == 'E')) {
            i++;
            boolean negativeExponent = false;
            if (i < end && (in[i] == '-' || in[i] == '+'))
                negativeExponent = in[i++] == '-';
            int e = 0;
            final int first = i;
            while (i < end && in[i] >= '0' && in[i] <= '9' && i - first < 4)
                e = 10 * e + (in[i++] - '0');
            if (i == first)
                return Float.NaN;
            exponent += negativeExponent ? -e : e;
        }
        if (i != end || mantissa >= 1L << 53 || exponent < -22 || exponent > 22)
            return Float.NaN;
        final double d = exponent < 0 ? mantissa / POWERS[-exponent] : mantissa * POWERS[exponent];
        final float f = (float) d;
        if ((float) Math.nextDown(d) != f || (float) Math.nextUp(d) != f)
            return Float.NaN;
        return negative ? -f : f;
    }

    /** Whether a field ends before the byte at: a blank, the end of the line or input, a comment, a continuation. */
    private boolean endsField(final int at) {
        return at >= in.length || in[at] == '\n' || isBlank(at) || in[at] == '#' || continuation(at);
    }

    /** Bytes of 0x80 and above (UTF-8 text in names) are not blanks; they are negative as Java bytes. */
    private boolean isBlank(final int at) {
        return at >= in.length || (in[at] >= 0 && in[at] <= ' ' && in[at] != '\n' && checkText(at));
    }

    /** Control characters other than blanks mean the input is not text. */
    private boolean checkText(final int at) {
        final byte b = in[at];
        if (b >= 0 && b < ' ' && b != '\t' && b != '\r' && b != '\f' && b != 0x0B)
            throw error("byte 0x" + Integer.toHexString(b & 0xFF) + " is not text: is this an OBJ file?");
        return true;
    }

    /** A backslash that ends the line (before any CR) continues the statement on the next line. */
    private boolean continuation(final int at) {
        if (in[at] != '\\')
            return false;
        int k = at + 1;
        while (k < in.length && in[k] == '\r')
            k++;
        return k >= in.length || in[k] == '\n';
    }

    /** Skips blanks and line continuations within the statement. */
    private void skipBlanks() {
        while (pos < in.length) {
            if (continuation(pos)) {
                while (in[pos] != '\n' && pos + 1 < in.length)
                    pos++;
                pos++;
                line++;
            } else if (in[pos] != '\n' && isBlank(pos)) {
                pos++;
            } else {
                return;
            }
        }
    }

    /** At the end of the statement: end of line or input, or a comment. */
    private boolean atEnd() {
        return pos >= in.length || in[pos] == '\n' || in[pos] == '#';
    }

    private void skipStatement() {
        while (true) {
            skipBlanks();
            if (atEnd())
                break;
            pos++;
        }
        skipRestOfLine();
    }

    /** Skips to the end of the line; a comment line does not continue. */
    private void skipRestOfLine() {
        while (pos < in.length && in[pos] != '\n') {
            if (in[pos] == 0)
                checkText(pos);
            pos++;
        }
    }

    private void nextLine() {
        skipRestOfLine();
        if (pos < in.length) {
            pos++;
            line++;
        }
    }

    /** The input's text for a message: at most MAX_TEXT bytes, control characters shown as \\xNN. */
    private String text(final int from, final int to) {
        final String raw = new String(in, from, Math.min(to - from, MAX_TEXT), StandardCharsets.UTF_8);
        final StringBuilder b = new StringBuilder(raw.length());
        for (final char c : raw.toCharArray())
            if (c < ' ' && c != '\t')
                b.append(String.format("\\x%02x", (int) c));
            else
                b.append(c);
        return b.toString();
    }

    private ObjSyntaxException error(final String problem) {
        int end = statementStart;
        while (end < in.length && in[end] != '\n' && in[end] != '\r')
            end++;
        return new ObjSyntaxException(source, statementLine, problem, text(statementStart, end).strip());
    }
}
