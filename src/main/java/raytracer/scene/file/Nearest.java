package raytracer.scene.file;

import java.util.Collection;
import java.util.Locale;

/**
 * The known word a mistyped one was most likely meant to be: the nearest by edit distance (letters
 * inserted, deleted, replaced or two neighbours swapped, case ignored), if it is near enough to be a
 * typing mistake rather than another word: one edit for words up to four letters, two for longer
 * ones. Ties go to the first known word.
 */
final class Nearest {

    private Nearest() {
    }

    /** " (did you mean smooth?)" for "smoth", or "" when no known word is near. */
    static String suggestion(final String word, final Collection<String> known) {
        final String w = word.toLowerCase(Locale.ROOT);
        String best = null;
        int bestDistance = Integer.MAX_VALUE;
        for (final String k : known) {
            final int d = distance(w, k.toLowerCase(Locale.ROOT));
            if (d < bestDistance) {
                best = k;
                bestDistance = d;
            }
        }
        final int allowed = Math.min(w.length(), best == null ? 0 : best.length()) <= 4 ? 1 : 2;
        return best != null && bestDistance <= allowed ? " (did you mean " + best + "?)" : "";
    }

    /** The optimal string alignment distance: insertions, deletions, replacements and swaps of neighbours. */
    static int distance(final String a, final String b) {
        final int[][] d = new int[a.length() + 1][b.length() + 1];
        for (int i = 0; i <= a.length(); i++)
            d[i][0] = i;
        for (int j = 0; j <= b.length(); j++)
            d[0][j] = j;
        for (int i = 1; i <= a.length(); i++)
            for (int j = 1; j <= b.length(); j++) {
                final int cost = a.charAt(i - 1) == b.charAt(j - 1) ? 0 : 1;
                d[i][j] = Math.min(Math.min(d[i - 1][j] + 1, d[i][j - 1] + 1), d[i - 1][j - 1] + cost);
                if (i > 1 && j > 1 && a.charAt(i - 1) == b.charAt(j - 2) && a.charAt(i - 2) == b.charAt(j - 1))
                    d[i][j] = Math.min(d[i][j], d[i - 2][j - 2] + 1);
            }
        return d[a.length()][b.length()];
    }
}
