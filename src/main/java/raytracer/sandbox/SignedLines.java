package raytracer.sandbox;

import java.nio.charset.StandardCharsets;
import java.security.GeneralSecurityException;
import java.security.MessageDigest;
import java.security.SecureRandom;
import java.util.HexFormat;

import javax.crypto.Mac;
import javax.crypto.spec.SecretKeySpec;

/**
 * The sandbox JVM's lines to its parent, each signed with a secret the parent hands it on standard
 * input before any submitted class loads, and numbered: "@raytracer-sandbox MAC SEQ TEXT". The parent
 * believes a line only when its MAC (HMAC-SHA256 of "SEQ TEXT", 128 bits) fits and SEQ is the next
 * number, so output the submission manages to put on the same stream is told apart and counted, even
 * where no security manager keeps it off that stream. Both ends use this class.
 */
public final class SignedLines {

    public static final String PREFIX = "@raytracer-sandbox ";
    private static final String ALGORITHM = "HmacSHA256";
    private static final int MAC_BYTES = 16;

    private final Mac mac;
    private long next;

    /** The two ends, from the same secret (hex). */
    public SignedLines(final String secretHex) {
        try {
            mac = Mac.getInstance(ALGORITHM);
            mac.init(new SecretKeySpec(HexFormat.of().parseHex(secretHex), ALGORITHM));
        } catch (final GeneralSecurityException e) {
            throw new IllegalStateException(e);
        }
    }

    /** A fresh secret, as hex. */
    public static String newSecret() {
        final byte[] secret = new byte[32];
        new SecureRandom().nextBytes(secret);
        return HexFormat.of().formatHex(secret);
    }

    /** The next line to send with this text (one line: line breaks become spaces). */
    public synchronized String sign(final String text) {
        final String body = (next++) + " " + text.replace('\n', ' ').replace('\r', ' ');
        return PREFIX + tag(body) + " " + body;
    }

    /**
     * The text of a line if it is the next signed one; null for a line that is not the protocol's.
     *
     * @throws Forged for a line that looks like the protocol's but is not signed with the secret, or not next
     */
    public synchronized String verify(final String line) throws Forged {
        if (!line.startsWith(PREFIX))
            return null;
        final String rest = line.substring(PREFIX.length());
        final int space = rest.indexOf(' ');
        if (space < 0)
            throw new Forged(line);
        final String body = rest.substring(space + 1);
        final boolean signed = MessageDigest.isEqual(rest.substring(0, space).getBytes(StandardCharsets.US_ASCII),
                tag(body).getBytes(StandardCharsets.US_ASCII));
        final int seqEnd = body.indexOf(' ');
        if (!signed || seqEnd < 0 || !body.substring(0, seqEnd).equals(Long.toString(next)))
            throw new Forged(line);
        next++;
        return body.substring(seqEnd + 1);
    }

    private String tag(final String body) {
        final byte[] full;
        synchronized (mac) {
            full = mac.doFinal(body.getBytes(StandardCharsets.UTF_8));
        }
        return HexFormat.of().formatHex(full, 0, MAC_BYTES);
    }

    /** A line in the protocol's form that its secret did not sign. */
    public static final class Forged extends Exception {
        private static final long serialVersionUID = 1L;

        Forged(final String line) {
            super("not signed: " + (line.length() > 200 ? line.substring(0, 200) + "…" : line));
        }
    }
}
