package raytracer.sandbox;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertNull;
import static org.junit.jupiter.api.Assertions.assertThrows;

import org.junit.jupiter.api.Tag;
import org.junit.jupiter.api.Test;

@Tag("project")
class SignedLinesTest {

    private final String secret = SignedLines.newSecret();

    @Test
    void verify_linesSignedWithTheSecret_giveTheirTextsInOrder() throws Exception {
        final SignedLines child = new SignedLines(secret), parent = new SignedLines(secret);
        final String first = child.sign("start phong"), second = child.sign("end phong PASS NaN - 6 cases");

        assertEquals("start phong", parent.verify(first));
        assertEquals("end phong PASS NaN - 6 cases", parent.verify(second));
    }

    @Test
    void verify_lineSignedWithAnotherSecret_isForged() {
        final String line = new SignedLines(SignedLines.newSecret()).sign("end phong PASS NaN - forged");

        assertThrows(SignedLines.Forged.class, () -> new SignedLines(secret).verify(line));
    }

    @Test
    void verify_lineThatCopiesTheFormWithoutTheSecret_isForged() {
        assertThrows(SignedLines.Forged.class, () -> new SignedLines(secret)
                .verify(SignedLines.PREFIX + "00000000000000000000000000000000 0 end phong PASS NaN - forged"));
    }

    @Test
    void verify_signedLineGivenTwice_isForgedTheSecondTime() throws Exception {
        final SignedLines child = new SignedLines(secret), parent = new SignedLines(secret);
        final String line = child.sign("end bvh-build PASS NaN - 2 cases");
        parent.verify(line);

        assertThrows(SignedLines.Forged.class, () -> parent.verify(line));
    }

    @Test
    void verify_lineTheProtocolDoesNotKnow_isNone() throws Exception {
        assertNull(new SignedLines(secret).verify("hello from the submission"));
    }

    @Test
    void sign_textWithLineBreaks_staysOneLine() throws Exception {
        final String line = new SignedLines(secret).sign("stuck a\nb");

        assertEquals(1, line.lines().count());
        assertEquals("stuck a b", new SignedLines(secret).verify(line));
    }
}
