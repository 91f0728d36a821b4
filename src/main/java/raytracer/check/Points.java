package raytracer.check;

import java.io.IOException;
import java.nio.charset.StandardCharsets;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.LinkedHashMap;
import java.util.List;
import java.util.Map;
import java.util.Set;
import java.util.stream.Collectors;

import raytracer.check.course.Catalog;
import raytracer.check.course.Check;

/**
 * A teacher's points per check, from a small text file: a line {@code check-name = points} per check
 * ({@code #} starts a comment); checks it does not name are worth nothing. A passed check earns its
 * points.
 */
public final class Points {

    private Points() {
    }

    /**
     * @throws IllegalArgumentException naming the file and line of a line that is not "name = number", or
     *                                  of a name that is no check
     */
    public static Map<String, Double> read(final Path file) {
        final List<String> lines;
        try {
            lines = Files.readAllLines(file, StandardCharsets.UTF_8);
        } catch (final IOException e) {
            throw new IllegalArgumentException("--points " + file + ": cannot read it: " + e.getMessage());
        }
        final Set<String> names = Catalog.all().stream().map(Check::name).collect(Collectors.toSet());
        final Map<String, Double> points = new LinkedHashMap<>();
        for (int i = 0; i < lines.size(); i++) {
            final String line = lines.get(i).replaceFirst("#.*", "").strip();
            if (line.isEmpty())
                continue;
            final String[] parts = line.split("\\s*=\\s*", 2);
            final String where = file + ":" + (i + 1) + ": ";
            if (parts.length != 2)
                throw new IllegalArgumentException(where + "expected 'check-name = points', found \"" + line + "\"");
            if (!names.contains(parts[0]))
                throw new IllegalArgumentException(where + "'" + parts[0] + "' is not a check (check --json lists them)");
            try {
                final double p = Double.parseDouble(parts[1]);
                if (!(p >= 0) || Double.isInfinite(p))
                    throw new NumberFormatException();
                points.put(parts[0], p);
            } catch (final NumberFormatException e) {
                throw new IllegalArgumentException(where + "\"" + parts[1] + "\" is not a number of points (0 or more)");
            }
        }
        return points;
    }
}
