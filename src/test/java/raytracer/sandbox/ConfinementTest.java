package raytracer.sandbox;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertNull;
import static org.junit.jupiter.api.Assertions.assertSame;

import java.io.FilePermission;
import java.net.SocketPermission;
import java.security.AccessControlException;

import org.junit.jupiter.api.Tag;
import org.junit.jupiter.api.Test;

@SuppressWarnings("removal")
@Tag("project")
class ConfinementTest {

    private static String said(final java.security.Permission p) {
        return Confinement.describe(new AccessControlException("access denied", p));
    }

    @Test
    void describe_writeOutsideTheFolder_namesTheFile() {
        assertEquals("the submission tried to write /tmp/x, outside its working folder, which the check does not allow",
                said(new FilePermission("/tmp/x", "write")));
    }

    @Test
    void describe_connection_namesTheAddress() {
        assertEquals("the submission tried to open a network connection (127.0.0.1:8080), which the check does not allow",
                said(new SocketPermission("127.0.0.1:8080", "connect,resolve")));
    }

    @Test
    void describe_process_saysSo() {
        assertEquals("the submission tried to start a process, which the check does not allow",
                said(new FilePermission("<<ALL FILES>>", "execute")));
    }

    @Test
    void describe_exit_namesTheStatus() {
        assertEquals("the submission tried to call System.exit(3), which the check does not allow",
                said(new RuntimePermission("exitVM.3")));
    }

    @Test
    void describe_standardOutputsDescriptor_saysWhyItMatters() {
        assertEquals("the submission tried to write to a standard stream's file descriptor, where the check's verdicts "
                + "go, which the check does not allow", said(new RuntimePermission("writeFileDescriptor")));
    }

    @Test
    void refusalIn_wrappedRefusal_isFound() {
        final AccessControlException denied = new AccessControlException("access denied", new RuntimePermission("setIO"));

        assertSame(denied, Confinement.refusalIn(new ExceptionInInitializerError(denied)));
        assertNull(Confinement.refusalIn(new IllegalStateException("not a refusal")));
    }
}
