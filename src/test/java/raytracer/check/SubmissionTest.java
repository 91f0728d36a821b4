package raytracer.check;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertThrows;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.io.IOException;
import java.io.OutputStream;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.List;
import java.util.stream.Stream;
import java.util.zip.ZipEntry;
import java.util.zip.ZipOutputStream;

import org.junit.jupiter.api.Tag;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;

/** What a handed-in folder, jar or zip holds, as check and render --impl find it. */
@Tag("project")
class SubmissionTest {

    @TempDir
    Path dir;

    /** A zip (or jar) of the folder's files, under the prefix. */
    private Path archive(final Path folder, final String name, final String prefix) throws IOException {
        final Path file = dir.resolve(name);
        try (OutputStream out = Files.newOutputStream(file); ZipOutputStream zip = new ZipOutputStream(out);
                Stream<Path> files = Files.walk(folder)) {
            for (final Path f : files.filter(Files::isRegularFile).toList()) {
                zip.putNextEntry(new ZipEntry(prefix + folder.relativize(f).toString().replace('\\', '/')));
                zip.write(Files.readAllBytes(f));
                zip.closeEntry();
            }
        }
        return file;
    }

    @Test
    void open_emptyFolder_isNothingToGrade() throws Exception {
        final Submission.NotGradable e = assertThrows(Submission.NotGradable.class,
                () -> Submission.open(Files.createDirectories(dir.resolve("empty"))));

        assertFalse(e.unreadable());
        assertTrue(e.getMessage().startsWith("no impl sources or classes of the course (GeomFactory.java, "), e.getMessage());
    }

    @Test
    void open_jarOfSourcesOnly_isCompiledLikeAFolder() throws Exception {
        Fixtures.solutionSources(dir.resolve("sources/src"), false);

        try (Submission s = Submission.open(archive(dir.resolve("sources"), "sources.jar", ""))) {
            assertEquals(List.of("GeomFactory", "Plane", "Sphere", "ShaderFactory", "CheckerBoard", "Phong", "OBJReader",
                    "BVH"), s.implClasses());
            assertTrue(Files.isRegularFile(s.classes().resolve("raytracer/geom/Plane.class")));
        }
    }

    @Test
    void open_jarOfClassesAtItsRoot_isUsedAsItIs() throws Exception {
        final Path jar = archive(Fixtures.solution(dir.resolve("c"), false), "classes.jar", "");

        try (Submission s = Submission.open(jar)) {
            assertEquals(jar, s.classes());
            assertEquals(List.of(), s.missing());
        }
    }

    @Test
    void open_zipOfAProjectInAFolder_findsItsSourcesAndModel() throws Exception {
        final Path project = dir.resolve("p");
        Fixtures.solutionSources(project.resolve("alice/impl"), false);
        Files.createDirectories(project.resolve("alice/obj"));
        Files.copy(Path.of("scenes/pebble.obj"), project.resolve("alice/obj/bunny.obj"));

        try (Submission s = Submission.open(archive(project, "alice.zip", ""))) {
            assertEquals(8, s.implClasses().size());
            assertTrue(s.model().endsWith(Path.of("alice/obj/bunny.obj")), s.model().toString());
        }
    }

    @Test
    void open_brokenJar_isUnreadableNamingTheProblem() throws Exception {
        final Path jar = Files.writeString(dir.resolve("broken.jar"), "not a jar");

        final Submission.NotGradable e = assertThrows(Submission.NotGradable.class, () -> Submission.open(jar));

        assertTrue(e.unreadable());
        assertEquals("not a readable jar or zip (zip END header not found)", e.getMessage());
    }

    @Test
    void open_zipWithAnEntryOutsideItsFolder_isUnreadable() throws Exception {
        final Path zip = dir.resolve("slip.zip");
        try (OutputStream out = Files.newOutputStream(zip); ZipOutputStream z = new ZipOutputStream(out)) {
            z.putNextEntry(new ZipEntry("../../evil.java"));
            z.write("class Evil {}".getBytes());
            z.closeEntry();
        }

        final Submission.NotGradable e = assertThrows(Submission.NotGradable.class, () -> Submission.open(zip));

        assertTrue(e.getMessage().startsWith("not unpacked: the entry '../../evil.java' leads outside"), e.getMessage());
    }

    @Test
    void open_eclipseProjectWithSourcesAndClasses_compilesTheSources() throws Exception {
        final Path project = dir.resolve("eclipse");
        Fixtures.solutionSources(project.resolve("src"), false);
        Files.createDirectories(project.resolve("bin/raytracer/geom"));
        Files.writeString(project.resolve("bin/raytracer/geom/Plane.class"), "stale, and not even a class");

        try (Submission s = Submission.open(project)) {
            assertFalse(s.classes().startsWith(project), s.classes().toString());
            assertEquals(List.of(), s.compileErrors());
        }
    }

    @Test
    void open_sourcesWithoutPhong_namePhongMissingAndShaderFactoryNotCompiled() throws Exception {
        final Path project = dir.resolve("nophong");
        Fixtures.solutionSources(project.resolve("impl"), false);
        Files.delete(project.resolve("impl/raytracer/shade/Phong.java"));

        try (Submission s = Submission.open(project)) {
            assertEquals(List.of("Phong"), s.missing());
            assertTrue(s.notCompiled().get("raytracer.shade.ShaderFactory").startsWith("ShaderFactory did not compile, "
                    + "because Phong is missing from the submission (impl/raytracer/shade/ShaderFactory.java:"),
                    s.notCompiled().toString());
            assertFalse(s.implClasses().contains("ShaderFactory"));
            assertTrue(s.implClasses().contains("CheckerBoard"));
        }
    }

    @Test
    void open_frameworkCopiesAndTests_areLeftOutAndNamed() throws Exception {
        final Path project = dir.resolve("copies");
        Fixtures.solutionSources(project.resolve("src"), false);
        Files.createDirectories(project.resolve("src/raytracer/math"));
        Files.writeString(project.resolve("src/raytracer/math/Vec3.java"), "package raytracer.math;\npublic class Vec3 {}\n");
        Files.writeString(project.resolve("src/raytracer/geom/PlaneTest.java"),
                "package raytracer.geom;\nimport org.junit.jupiter.api.Test;\nclass PlaneTest {}\n");

        try (Submission s = Submission.open(project)) {
            assertEquals(List.of("Vec3"), s.frameworkCopies());
            assertEquals(List.of("raytracer.geom.PlaneTest"), s.testsLeftOut());
            assertEquals(List.of(), s.compileErrors());
        }
    }

    @Test
    void close_compiledSubmission_removesItsTemporaryClasses() throws Exception {
        Fixtures.solutionSources(dir.resolve("t/impl"), false);
        final Path classes;
        try (Submission s = Submission.open(dir.resolve("t"))) {
            classes = s.classes();
            assertTrue(Files.isDirectory(classes));
        }

        assertFalse(Files.exists(classes));
    }

    @Test
    void open_shaderOfItsOwnName_isNotMissing() throws Exception {
        // The course names GeomFactory, ShaderFactory, OBJReader and BVH; what they make, a solution names.
        final Path project = dir.resolve("own-names");
        Fixtures.solutionSources(project.resolve("src"), false);
        final Path shade = project.resolve("src/raytracer/shade");
        Files.writeString(shade.resolve("MyPhong.java"), Files.readString(shade.resolve("Phong.java"))
                .replaceAll("\\bPhong\\b", "MyPhong"));
        Files.delete(shade.resolve("Phong.java"));
        Files.writeString(shade.resolve("ShaderFactory.java"), Files.readString(shade.resolve("ShaderFactory.java"))
                .replaceAll("\\bPhong\\b", "MyPhong"));

        try (Submission s = Submission.open(project)) {
            assertEquals(List.of(), s.missing());
            assertEquals(List.of(), s.compileErrors());
        }
    }
}
