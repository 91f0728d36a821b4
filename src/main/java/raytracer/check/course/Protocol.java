package raytracer.check.course;

import java.util.LinkedHashMap;
import java.util.Locale;
import java.util.Map;
import java.util.stream.Collectors;

/**
 * A verdict as the one line the check JVM hands its parent ("STATUS SECONDS NUMBERS FIGURE", NUMBERS as
 * name=value,... or "-"), inside the sandbox's signed "end" line.
 */
public final class Protocol {

    private Protocol() {
    }

    public static String encode(final Verdict v) {
        final String numbers = v.numbers().isEmpty() ? "-" : v.numbers().entrySet().stream()
                .map(e -> e.getKey() + "=" + e.getValue()).collect(Collectors.joining(","));
        return v.status() + " " + String.format(Locale.ROOT, "%s", v.seconds()) + " " + numbers + " " + oneLine(v.figure());
    }

    /**
     * The verdict a line holds.
     *
     * @throws IllegalArgumentException for a line that holds none
     */
    public static Verdict decode(final String line) {
        final String[] words = line.split(" ", 4);
        if (words.length < 3)
            throw new IllegalArgumentException("not a verdict: " + line);
        return new Verdict(Status.valueOf(words[0]), words.length == 4 ? words[3] : "", Double.parseDouble(words[1]),
                numbers(words[2]));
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
