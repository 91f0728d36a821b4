package raytracer.obj;

import static org.junit.jupiter.api.Assertions.assertTimeoutPreemptively;
import static org.junit.jupiter.api.Assertions.fail;

import java.io.ByteArrayInputStream;
import java.io.StringWriter;
import java.nio.charset.StandardCharsets;
import java.time.Duration;
import java.util.SplittableRandom;

import org.junit.jupiter.api.Tag;
import org.junit.jupiter.api.Test;

import raytracer.mesh.SubdividedOctahedron;

/**
 * Seeded mutations of valid OBJ files: the parser either reads them or rejects them with an
 * {@link ObjSyntaxException}; nothing else escapes, nothing hangs, nothing runs out of memory.
 * {@code -Dfuzz.cases=N} runs more cases than the 10,000 of the normal build.
 */
@Tag("project")
class ObjFuzzTest {

    private static final String[] PIECES = { "v", "f", "vt", "vn", "o", "g", "#", "\\", "/", "//", "-", "+", "e", ".",
            "0", "1", "-1", "7", "1e999", "nan", "inf", "1e-45", "\t", " ", "\r\n", "\n", "\u0000", "é", "99999999999",
            "0.5", "-3.4e-3", "f 1 2 3", "v 0 0 0", "usemtl x", "s off", "l 1 2" };

    private static byte[] seed(final SplittableRandom random) throws Exception {
        final StringWriter w = new StringWriter();
        ObjWriter.write(SubdividedOctahedron.generate(random.nextInt(3), d -> 1 + 0.1 * d[1]), "seed", w);
        return w.toString().getBytes(StandardCharsets.UTF_8);
    }

    private static byte[] mutate(final byte[] base, final SplittableRandom random) {
        final StringBuilder b = new StringBuilder(new String(base, StandardCharsets.ISO_8859_1));
        final int edits = 1 + random.nextInt(6);
        for (int e = 0; e < edits; e++) {
            final int at = random.nextInt(b.length() + 1);
            switch (random.nextInt(4)) {
                case 0 -> b.insert(at, PIECES[random.nextInt(PIECES.length)]);
                case 1 -> b.delete(at, Math.min(b.length(), at + random.nextInt(8)));
                case 2 -> {
                    if (at < b.length())
                        b.setCharAt(at, (char) random.nextInt(256));
                }
                default -> {
                    final int from = random.nextInt(b.length() + 1);
                    b.insert(at, b.substring(from, Math.min(b.length(), from + random.nextInt(40))));
                }
            }
        }
        return b.toString().getBytes(StandardCharsets.ISO_8859_1);
    }

    @Test
    void parse_mutatedFiles_eitherReadOrRejectedWithAClearError() {
        final int cases = Integer.getInteger("fuzz.cases", 10_000);
        final SplittableRandom random = new SplittableRandom(20261213);
        assertTimeoutPreemptively(Duration.ofSeconds(Math.max(60, cases / 100)), () -> {
            final byte[][] seeds = { seed(random), seed(random), seed(random) };
            for (int i = 0; i < cases; i++) {
                final byte[] input = mutate(seeds[i % seeds.length], random);
                final long start = System.nanoTime();
                try {
                    ObjParser.read(new ByteArrayInputStream(input), "fuzz", 1, 0, 0, 0);
                } catch (final ObjSyntaxException expected) {
                    if (!expected.getMessage().startsWith("fuzz:" + expected.line() + ": "))
                        fail("case " + i + ": message without input and line: " + expected.getMessage());
                } catch (final RuntimeException | Error e) {
                    throw new AssertionError("case " + i + " threw " + e + " for input:\n"
                            + new String(input, StandardCharsets.ISO_8859_1), e);
                }
                if (System.nanoTime() - start > 1_000_000_000L)
                    fail("case " + i + " took more than a second");
            }
        });
    }
}
