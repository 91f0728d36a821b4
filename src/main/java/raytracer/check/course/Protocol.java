package raytracer.check.course;

import java.util.LinkedHashMap;
import java.util.Locale;
import java.util.Map;
import java.util.stream.Collectors;

/**
 * The lines the check JVM writes for its parent, one per event: a check started, a check ended with
 * its verdict. Every line starts with {@link #PREFIX}, so anything else an implementation prints is
 * told apart from them.
 */
public final class Protocol {

    public static final String PREFIX = "@raytracer-check ";

    /** One event: a start (verdict null) or an end. */
    public record Event(String name, Verdict verdict) {
        public boolean isStart() {
            return verdict == null;
        }
    }

    private Protocol() {
    }

    public static String start(final String name) {
        return PREFIX + "start " + name;
    }

    /** The end of a check: "end NAME STATUS SECONDS NUMBERS FIGURE", NUMBERS as name=value,... or "-". */
    public static String end(final String name, final Verdict v) {
        final String numbers = v.numbers().isEmpty() ? "-" : v.numbers().entrySet().stream()
                .map(e -> e.getKey() + "=" + e.getValue()).collect(Collectors.joining(","));
        return PREFIX + "end " + name + " " + v.status() + " " + String.format(Locale.ROOT, "%s", v.seconds()) + " "
                + numbers + " " + oneLine(v.figure());
    }

    /** The event a line holds, or null for a line that is not the protocol's. */
    public static Event parse(final String line) {
        if (!line.startsWith(PREFIX))
            return null;
        final String[] words = line.substring(PREFIX.length()).split(" ", 6);
        try {
            if (words[0].equals("start") && words.length == 2)
                return new Event(words[1], null);
            if (words[0].equals("end") && words.length >= 5)
                return new Event(words[1], new Verdict(Status.valueOf(words[2]), words.length == 6 ? words[5] : "",
                        Double.parseDouble(words[3]), numbers(words[4])));
        } catch (final IllegalArgumentException e) {
            return null;
        }
        return null;
    }

    private static Map<String, Double> numbers(final String field) {
        final Map<String, Double> numbers = new LinkedHashMap<>();
        if (!field.equals("-"))
            for (final String pair : field.split(",")) {
                final int eq = pair.indexOf('=');
                if (eq < 1)
                    throw new IllegalArgumentException("not name=value: " + pair);
                numbers.put(pair.substring(0, eq), Double.parseDouble(pair.substring(eq + 1)));
            }
        return numbers;
    }

    /** The text with line breaks and other control characters as spaces, so that it fits one line. */
    public static String oneLine(final String s) {
        final StringBuilder b = new StringBuilder(s.length());
        for (int i = 0; i < s.length(); i++) {
            final char c = s.charAt(i);
            b.append(Character.isISOControl(c) ? ' ' : c);
        }
        return b.toString().strip();
    }
}
