package raytracer.sandbox;

import java.io.Closeable;
import java.io.IOException;
import java.io.InputStream;
import java.net.MalformedURLException;
import java.net.URL;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.Set;
import java.util.TreeSet;
import java.util.stream.Stream;
import java.util.zip.ZipEntry;
import java.util.zip.ZipFile;

/**
 * The files of a folder or jar of compiled classes, by their path inside it ("raytracer/geom/Plane.class"),
 * read as they are asked for.
 */
public final class ClassSource implements Closeable {

    private final Path location;
    /** The open jar, or null for a folder. */
    private final ZipFile jar;
    private final Set<String> classNames;

    private ClassSource(final Path location, final ZipFile jar, final Set<String> classNames) {
        this.location = location;
        this.jar = jar;
        this.classNames = classNames;
    }

    /**
     * Opens a folder or a jar of classes.
     *
     * @throws IOException naming the file when it is neither a folder nor a readable jar
     */
    public static ClassSource open(final Path given) throws IOException {
        // Normalised, so that "./bin" holds what "bin" holds: a file is looked up below it by prefix.
        final Path location = given.toAbsolutePath().normalize();
        final Set<String> names = new TreeSet<>();
        if (Files.isDirectory(location)) {
            try (Stream<Path> files = Files.walk(location)) {
                files.filter(f -> f.toString().endsWith(".class") && Files.isRegularFile(f))
                        .forEach(f -> names.add(className(location.relativize(f).toString().replace('\\', '/'))));
            }
            return new ClassSource(location, null, Set.copyOf(names));
        }
        final ZipFile jar = new ZipFile(location.toFile());
        jar.stream().filter(e -> !e.isDirectory() && e.getName().endsWith(".class"))
                .forEach(e -> names.add(className(e.getName())));
        return new ClassSource(location, jar, Set.copyOf(names));
    }

    /** "raytracer.geom.Plane" for "raytracer/geom/Plane.class". */
    private static String className(final String path) {
        return path.substring(0, path.length() - ".class".length()).replace('/', '.');
    }

    /** The binary names of every class it holds, module-info and multi-release copies included. */
    public Set<String> classNames() {
        return classNames;
    }

    /** Whether it holds the class. */
    public boolean has(final String className) {
        return classNames.contains(className);
    }

    /** The folder or jar. */
    public Path location() {
        return location;
    }

    /** The file at that path inside, or null when there is none. */
    public byte[] read(final String path) throws IOException {
        if (jar == null) {
            final Path file = location.resolve(path).normalize();
            return file.startsWith(location) && Files.isRegularFile(file) ? Files.readAllBytes(file) : null;
        }
        final ZipEntry entry = jar.getEntry(path);
        if (entry == null || entry.isDirectory())
            return null;
        try (InputStream in = jar.getInputStream(entry)) {
            return in.readAllBytes();
        }
    }

    /** A URL of the file at that path inside, or null when there is none. */
    public URL url(final String path) throws MalformedURLException {
        if (jar == null) {
            final Path file = location.resolve(path).normalize();
            return file.startsWith(location) && Files.isRegularFile(file) ? file.toUri().toURL() : null;
        }
        return jar.getEntry(path) == null ? null : new URL("jar:" + location.toUri() + "!/" + path);
    }

    @Override
    public void close() throws IOException {
        if (jar != null)
            jar.close();
    }
}
