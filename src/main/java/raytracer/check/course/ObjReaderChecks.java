package raytracer.check.course;

import static raytracer.check.course.BehaviourChecks.INF;
import static raytracer.check.course.BehaviourChecks.gray;

import java.io.ByteArrayInputStream;
import java.io.FileNotFoundException;
import java.io.InputStream;
import java.nio.charset.StandardCharsets;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.List;

import raytracer.core.Hit;
import raytracer.core.OBJReader;
import raytracer.core.Obj;
import raytracer.core.def.Accelerator;
import raytracer.core.def.StandardObj;
import raytracer.geom.BBox;
import raytracer.math.Point;
import raytracer.math.Ray;
import raytracer.math.Vec3;

/**
 * The course's OBJReader: scale before translate, statements it skips, a missing file, and the
 * exceptions its Javadoc names.
 */
final class ObjReaderChecks {

    private ObjReaderChecks() {
    }

    /** An accelerator that keeps what the reader adds, in order. */
    private static final class Collected extends Accelerator {
        final List<Obj> objects = new ArrayList<>();

        @Override
        public void add(final Obj obj) {
            objects.add(obj);
        }

        @Override
        public BBox bbox() {
            return objects.stream().map(Obj::bbox).reduce(BBox.EMPTY, BBox::surround);
        }

        @Override
        public Hit hit(final Ray ray, final Obj obj, final float tmin, final float tmax) {
            return Hit.No.get();
        }
    }

    private static final String SMALL_OBJ = """
            # two triangles, a normal and statements to skip
            o thing
            v 0 0 0
            v 1 0 0

            v 0 1 0
            v 0 0 1
            vn 0 0 1
            g group
            f 1 2 3
            # the second
            f 1 3 4
            """;

    /** Reads the two-triangle file with scale 2 and translate (1, 2, 3) and checks what arrived. */
    private static void checkRead(final Tally tally, final String how, final Collected into) {
        tally.that(into.objects.size() == 2, how + ": " + into.objects.size() + " objects added, expected 2");
        if (into.objects.size() != 2)
            return;
        tally.that(into.objects.get(0) instanceof StandardObj, how + ": the objects are not StandardObj");
        // Scaled first, then moved: (0,0,0), (1,0,0), (0,1,0) become (1,2,3), (3,2,3), (1,4,3).
        final BBox first = BBox.create(new Point(1, 2, 3), new Point(3, 4, 3));
        final BBox second = BBox.create(new Point(1, 2, 3), new Point(1, 4, 5));
        tally.that(into.objects.get(0).bbox().equals(first),
                how + ": first triangle's box " + into.objects.get(0).bbox() + ", expected " + first);
        tally.that(into.objects.get(1).bbox().equals(second),
                how + ": second triangle's box " + into.objects.get(1).bbox() + ", expected " + second);
        final Hit h = into.objects.get(0).hit(new Ray(new Point(1.5f, 2.5f, 0), Vec3.Z), null, 0, INF);
        tally.that(h.hits() && Math.abs(h.getParameter() - 3) < 1e-4, how + ": the first triangle is not where it belongs");
    }

    static Verdict objReader(final Setup setup) throws Exception {
        final Tally tally = new Tally();
        final Path file = Files.createTempFile(setup.work(), "small", ".obj");
        Files.writeString(file, SMALL_OBJ, StandardCharsets.US_ASCII);
        final Vec3 move = new Vec3(1, 2, 3);
        final Collected fromFile = new Collected();
        OBJReader.read(file.toString(), fromFile, gray(), 2, move);
        checkRead(tally, "from a file", fromFile);
        final Collected fromStream = new Collected();
        try (InputStream in = new ByteArrayInputStream(SMALL_OBJ.getBytes(StandardCharsets.US_ASCII))) {
            OBJReader.read(in, fromStream, gray(), 2, move);
        }
        checkRead(tally, "from a stream", fromStream);
        final String missing = setup.work().resolve("no-such-model.obj").toString();
        tally.throwsOf(FileNotFoundException.class, "read(missing file)",
                () -> OBJReader.read(missing, new Collected(), gray(), 1, Vec3.ZERO));
        final Class<IllegalArgumentException> iae = IllegalArgumentException.class;
        final String f = file.toString();
        if (Edition.ofBvh() != Edition.EDITION_2015)
            nullStream(tally);
        tally.throwsOf(iae, "read(file, null accelerator, ...)", () -> OBJReader.read(f, null, gray(), 1, move));
        tally.throwsOf(iae, "read(file, acc, null shader, ...)", () -> OBJReader.read(f, new Collected(), null, 1, move));
        tally.throwsOf(iae, "read(file, ..., scale NaN, ...)",
                () -> OBJReader.read(f, new Collected(), gray(), Float.NaN, move));
        tally.throwsOf(iae, "read(file, ..., null translate)", () -> OBJReader.read(f, new Collected(), gray(), 1, null));
        tally.throwsOf(iae, "read(file, ..., infinite translate)",
                () -> OBJReader.read(f, new Collected(), gray(), 1, new Vec3(INF, 0, 0)));
        return tally.verdict();
    }

    /** A second file for a second read: three triangles of a tetrahedron 10 along x. */
    private static final String OTHER_OBJ = """
            v 10 0 0
            v 11 0 0
            v 10 1 0
            v 10 0 1
            f 1 2 3
            f 1 3 4
            f 2 3 4
            """;

    /**
     * Two files read one after the other by the same classes, then the first again from a stream: each
     * read holds what its own file says, as the Javadoc's "Reads an OBJ file" asks of every call (a
     * reader that keeps its vertices in a static list reads the second file wrong).
     */
    static Verdict objReaderTwice(final Setup setup) throws Exception {
        final Tally tally = new Tally();
        final Path first = Files.createTempFile(setup.work(), "first", ".obj");
        final Path second = Files.createTempFile(setup.work(), "second", ".obj");
        Files.writeString(first, SMALL_OBJ, StandardCharsets.US_ASCII);
        Files.writeString(second, OTHER_OBJ, StandardCharsets.US_ASCII);
        final Collected a = new Collected(), b = new Collected(), c = new Collected();
        OBJReader.read(first.toString(), a, gray(), 2, new Vec3(1, 2, 3));
        OBJReader.read(second.toString(), b, gray(), 1, Vec3.ZERO);
        checkRead(tally, "the first file", a);
        tally.that(b.objects.size() == 3, "the second file read after the first: " + b.objects.size()
                + " objects added, expected its 3 (does the reader keep what it read before, in a static field?)");
        final List<BBox> expected = List.of(BBox.create(new Point(10, 0, 0), new Point(11, 1, 0)),
                BBox.create(new Point(10, 0, 0), new Point(10, 1, 1)), BBox.create(new Point(10, 0, 0), new Point(11, 1, 1)));
        for (int i = 0; i < Math.min(3, b.objects.size()); i++)
            tally.that(b.objects.get(i).bbox().equals(expected.get(i)), "the second file's triangle " + (i + 1) + " has "
                    + "the box " + b.objects.get(i).bbox() + ", expected " + expected.get(i)
                    + " (its own vertices, numbered from 1 in that file)");
        try (InputStream in = new ByteArrayInputStream(SMALL_OBJ.getBytes(StandardCharsets.US_ASCII))) {
            OBJReader.read(in, c, gray(), 2, new Vec3(1, 2, 3));
        }
        checkRead(tally, "the first file again, from a stream", c);
        return tally.verdict();
    }

    /** read(InputStream) given null: the 2020 and 2023 Javadoc name it, the 2015 one does not. */
    private static void nullStream(final Tally tally) {
        tally.throwsOf(IllegalArgumentException.class, "read((InputStream) null, ...)",
                () -> OBJReader.read((InputStream) null, new Collected(), gray(), 1, new Vec3(1, 2, 3)));
    }

    /**
     * read(String) with a null or empty name, which the course hands out written; and for a solution
     * of the 2015 BVHBase, read(InputStream) given null.
     */
    static Verdict objReaderFileName() {
        final Tally tally = new Tally();
        final Vec3 move = new Vec3(1, 2, 3);
        final Class<IllegalArgumentException> iae = IllegalArgumentException.class;
        tally.throwsOf(iae, "read((String) null, ...)", () -> OBJReader.read((String) null, new Collected(), gray(), 1, move));
        tally.throwsOf(iae, "read(\"\", ...)", () -> OBJReader.read("", new Collected(), gray(), 1, move));
        if (Edition.ofBvh() == Edition.EDITION_2015)
            nullStream(tally);
        return tally.verdict();
    }
}
