package raytracer.core;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertThrows;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.io.ByteArrayInputStream;
import java.io.FileNotFoundException;
import java.io.InputStream;
import java.nio.charset.StandardCharsets;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.HashSet;
import java.util.List;
import java.util.Set;

import org.junit.jupiter.api.Tag;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;

import raytracer.core.def.Accelerator;
import raytracer.core.def.StandardObj;
import raytracer.geom.BBox;
import raytracer.geom.GeomFactory;
import raytracer.math.Color;
import raytracer.math.Point;
import raytracer.math.Ray;
import raytracer.math.Vec3;
import raytracer.obj.ObjSyntaxException;
import raytracer.shade.SingleColor;

@Tag("project")
class OBJReaderTest {

    private static final Shader GRAY = new SingleColor(Color.GRAY);
    private static final Vec3 NONE = Vec3.ZERO;

    /** Collects what is added, like the course's ComparableAccelarator. */
    private static final class Collector extends Accelerator {
        final Set<Obj> objects = new HashSet<>();
        int added;

        @Override
        public void add(final Obj obj) {
            objects.add(obj);
            added++;
        }

        @Override
        public BBox bbox() {
            throw new UnsupportedOperationException();
        }

        @Override
        public Hit hit(final Ray ray, final Obj obj, final float tmin, final float tmax) {
            throw new UnsupportedOperationException();
        }
    }

    private static InputStream text(final String s) {
        return new ByteArrayInputStream(s.getBytes(StandardCharsets.UTF_8));
    }

    private static Obj triangle(final float... v) {
        return new StandardObj(GeomFactory.createTriangle(new Point(v[0], v[1], v[2]), new Point(v[3], v[4], v[5]),
                new Point(v[6], v[7], v[8])), GRAY);
    }

    @Test
    void read_simpleTriangle_addsItAsStandardObj() throws FileNotFoundException {
        final Collector c = new Collector();

        OBJReader.read(text("v -1 0 -1\nv 1 0 -1\nv -1 0 1\nf 1 2 3\n"), c, GRAY, 1, NONE);

        assertEquals(Set.of(triangle(-1, 0, -1, 1, 0, -1, -1, 0, 1)), c.objects);
    }

    @Test
    void read_scaleAndTranslate_scalesFirst() throws FileNotFoundException {
        final Collector c = new Collector();

        OBJReader.read(text("v 1 0 0\nv 0 1 0\nv 0 0 1\nf 1 2 3\n"), c, GRAY, 2, new Vec3(10, 20, 30));

        assertEquals(Set.of(triangle(12, 20, 30, 10, 22, 30, 10, 20, 32)), c.objects);
    }

    @Test
    void read_commentsBlankLinesAndOtherStatements_areIgnored() throws FileNotFoundException {
        final Collector c = new Collector();

        OBJReader.read(text("# a comment\n\no thing\nvn 0 1 0\nvt 0 0\nv 0 0 0\nusemtl red\nv 1 0 0 # trailing\n"
                + "v 0 1 0\ns off\nf 1 2 3 # done\n"), c, GRAY, 1, NONE);

        assertEquals(1, c.added);
    }

    @Test
    void read_faceCornerForms_useTheVertexIndex() throws FileNotFoundException {
        final Collector c = new Collector();

        OBJReader.read(text("v 0 0 0\nv 1 0 0\nv 0 1 0\nvt 0 0\nvn 0 0 1\nf 1/1 2//1 3/1/1\nf -3 -2 -1\n"), c, GRAY, 1,
                NONE);

        assertEquals(2, c.added);
        assertEquals(Set.of(triangle(0, 0, 0, 1, 0, 0, 0, 1, 0)), c.objects);
    }

    @Test
    void read_quad_becomesTwoTriangles() throws FileNotFoundException {
        final Collector c = new Collector();

        OBJReader.read(text("v 0 0 0\nv 1 0 0\nv 1 1 0\nv 0 1 0\nf 1 2 3 4\n"), c, GRAY, 1, NONE);

        assertEquals(Set.of(triangle(0, 0, 0, 1, 0, 0, 1, 1, 0), triangle(0, 0, 0, 1, 1, 0, 0, 1, 0)), c.objects);
    }

    @Test
    void read_brokenLine_namesLineAndAddsNothing() {
        final Collector c = new Collector();

        final ObjSyntaxException e = assertThrows(ObjSyntaxException.class,
                () -> OBJReader.read(text("v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\nv 1 x 0\n"), c, GRAY, 1, NONE));

        assertEquals(5, e.line());
        assertTrue(e.getMessage().startsWith("stream:5:"), e.getMessage());
        assertTrue(e.getMessage().contains("v 1 x 0"), e.getMessage());
        assertEquals(0, c.added);
    }

    @Test
    void read_badIndices_areRejected() {
        for (final String face : List.of("f 0 1 2", "f 1 2 4", "f 1 2 -4", "f 1 2", "f 1 a 2"))
            assertThrows(ObjSyntaxException.class,
                    () -> OBJReader.read(text("v 0 0 0\nv 1 0 0\nv 0 1 0\n" + face + "\n"), new Collector(), GRAY, 1, NONE),
                    face);
    }

    @Test
    void read_nonFiniteCoordinates_areRejected() {
        for (final String v : List.of("v 1e999 0 0", "v nan 0 0", "v 1 2"))
            assertThrows(ObjSyntaxException.class, () -> OBJReader.read(text(v + "\n"), new Collector(), GRAY, 1, NONE),
                    v);
    }

    @Test
    void read_file_namesTheFileInErrors(@TempDir final Path dir) throws Exception {
        final Path file = dir.resolve("broken.obj");
        Files.writeString(file, "v 0 0 0\nf 1 1\n");

        final ObjSyntaxException e = assertThrows(ObjSyntaxException.class,
                () -> OBJReader.read(file.toString(), new Collector(), GRAY, 1, NONE));

        assertTrue(e.getMessage().startsWith(file + ":2:"), e.getMessage());
    }

    @Test
    void read_file_readsLikeTheStream(@TempDir final Path dir) throws Exception {
        final Path file = dir.resolve("one.obj");
        Files.writeString(file, "v 0 0 0\r\nv 1 0 0\r\nv 0 1 0\r\nf 1 2 3\r\n");
        final Collector c = new Collector();

        OBJReader.read(file.toString(), c, GRAY, 1, NONE);

        assertEquals(Set.of(triangle(0, 0, 0, 1, 0, 0, 0, 1, 0)), c.objects);
    }

    @Test
    void read_missingFile_throwsFileNotFound() {
        assertThrows(FileNotFoundException.class,
                () -> OBJReader.read("no/such/file.obj", new Collector(), GRAY, 1, NONE));
    }

    @Test
    void read_badArguments_throwIllegalArgument() {
        final Collector c = new Collector();
        assertThrows(IllegalArgumentException.class, () -> OBJReader.read((String) null, c, GRAY, 1, NONE));
        assertThrows(IllegalArgumentException.class, () -> OBJReader.read("", c, GRAY, 1, NONE));
        assertThrows(IllegalArgumentException.class, () -> OBJReader.read((InputStream) null, c, GRAY, 1, NONE));
        assertThrows(IllegalArgumentException.class, () -> OBJReader.read(text(""), null, GRAY, 1, NONE));
        assertThrows(IllegalArgumentException.class, () -> OBJReader.read(text(""), c, null, 1, NONE));
        assertThrows(IllegalArgumentException.class, () -> OBJReader.read(text(""), c, GRAY, 1, null));
        assertThrows(IllegalArgumentException.class, () -> OBJReader.read(text(""), c, GRAY, 1, Vec3.INF));
        assertThrows(IllegalArgumentException.class, () -> OBJReader.read(text(""), c, GRAY, Float.NaN, NONE));
    }

    @Test
    void read_missingFileWithNullAccelerator_reportsTheArgumentFirst() {
        assertThrows(IllegalArgumentException.class, () -> OBJReader.read("no/such/file.obj", null, GRAY, 1, NONE));
    }
}
