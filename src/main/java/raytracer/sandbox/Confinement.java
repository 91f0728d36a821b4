package raytracer.sandbox;

import java.io.FilePermission;
import java.net.SocketPermission;
import java.nio.file.Files;
import java.nio.file.Path;
import java.security.AccessControlException;
import java.security.Permission;
import java.security.Permissions;
import java.security.Policy;
import java.security.ProtectionDomain;
import java.security.Security;
import java.util.Collection;
import java.util.PropertyPermission;

/**
 * What submitted code may do in its JVM, and the security manager that holds it to that (Java 17 to 23
 * have it; Java 24 removed it, and {@link #available()} says so). The submission's classes may read
 * what the task gives them (the model, the files a check writes) and their own class files, read and
 * write inside their working folder, read system properties, start, name, interrupt and shut down
 * threads (up to {@link ConfiningSecurityManager#MAX_THREADS} alive), and use the course's API packages
 * and their own.
 * Everything else is refused with a SecurityException: writing to the standard streams' file
 * descriptors (where the verdicts go), files elsewhere, sockets, starting processes, loading native
 * code, exiting the JVM, reflection past access checks, class loaders, the tool's own packages, and
 * replacing the security manager or the standard streams. The tool's code, the JDK's and the
 * libraries' keep every permission; the JDK checks the permissions of every class on the stack, so
 * code of the tool's called by the submission gets only the submission's.
 */
public final class Confinement {

    private Confinement() {
    }

    /** Whether this JVM has a security manager to confine code with: Java 17 to 23 (started with -Djava.security.manager=allow). */
    public static boolean available() {
        return Runtime.version().feature() < 24;
    }

    /** The option that lets a Java 18–23 JVM install a security manager once it runs (Java 17 allows it anyway). */
    public static final String ALLOW = "-Djava.security.manager=allow";

    /**
     * The submission's permissions.
     *
     * @param working  the task's working folder, which it may read and write
     * @param readable files it may read (the model), and folders whose files it may read (the task's inputs)
     * @param own      where its classes are (a folder or a jar)
     * @param packages the packages it may use: the course's, and its own
     */
    public static Permissions forSubmission(final Path working, final Collection<Path> readable, final Path own,
            final Collection<String> packages) {
        final Permissions p = new Permissions();
        final String dir = working.toAbsolutePath().normalize().toString();
        p.add(new FilePermission(dir, "read"));
        p.add(new FilePermission(dir + "/-", "read,write,delete"));
        for (final Path r : readable) {
            final String path = r.toAbsolutePath().normalize().toString();
            p.add(new FilePermission(path, "read"));
            if (Files.isDirectory(r))
                p.add(new FilePermission(path + "/-", "read"));
        }
        final String ownPath = own.toAbsolutePath().normalize().toString();
        p.add(new FilePermission(ownPath, "read"));
        p.add(new FilePermission(ownPath + "/-", "read"));
        p.add(new PropertyPermission("*", "read"));
        p.add(new RuntimePermission("accessDeclaredMembers"));
        // An executor's shutdown asks for it; it reaches only threads outside the JDK's system group.
        p.add(new RuntimePermission("modifyThread"));
        for (final String pkg : packages)
            p.add(new RuntimePermission("accessClassInPackage." + pkg));
        p.setReadOnly();
        return p;
    }

    /**
     * Confines this JVM from now on: every protection domain that does not carry permissions of its
     * own (as the submission's does) has all permissions, the tool's packages are restricted
     * ({@code package.access}), and the security manager checks every sensitive call.
     *
     * @throws UnsupportedOperationException on a JVM without a security manager
     */
    @SuppressWarnings("removal")
    static void install() {
        Policy.setPolicy(new Policy() {
            @Override
            public boolean implies(final ProtectionDomain domain, final Permission permission) {
                return true;
            }
        });
        final String restricted = Security.getProperty("package.access");
        Security.setProperty("package.access", (restricted == null || restricted.isBlank() ? "" : restricted + ",")
                + "raytracer.");
        System.setSecurityManager(new ConfiningSecurityManager());
    }

    /** The refusal of the security manager the throwable is, or has among its causes; null if none. */
    @SuppressWarnings("removal")
    public static Throwable refusalIn(final Throwable thrown) {
        for (Throwable t = thrown; t != null; t = t.getCause() == t ? null : t.getCause())
            if (t instanceof AccessControlException denied && denied.getPermission() != null
                    || t instanceof SecurityException && t.getMessage() != null && t.getMessage().startsWith(LIMIT))
                return t;
        return null;
    }

    /** What a refusal ({@link #refusalIn}) stopped, in words: "the submission tried to write /tmp/x, outside its working folder". */
    @SuppressWarnings("removal")
    public static String describe(final Throwable refusal) {
        if (refusal instanceof AccessControlException denied && denied.getPermission() != null)
            return "the submission tried to " + deed(denied.getPermission()) + ", which the check does not allow";
        return refusal.getMessage();
    }

    /** How the refusals of {@link ConfiningSecurityManager}'s own limits begin. */
    static final String LIMIT = "the check allows";

    private static String deed(final Permission p) {
        final String name = p.getName(), actions = p.getActions();
        if (p instanceof FilePermission)
            return actions.contains("execute") ? "start a process" : actions.contains("write") || actions.contains("delete")
                    ? "write " + name + ", outside its working folder" : "read " + name + ", a file the check did not give it";
        if (p instanceof SocketPermission)
            return "open a network connection (" + name + ")";
        if (name.startsWith("exitVM"))
            return "call System.exit(" + name.substring(name.indexOf('.') + 1) + ")";
        if (name.startsWith("accessClassInPackage."))
            return "use the tool's own classes (" + name.substring("accessClassInPackage.".length())
                    + "), which are not the course's";
        return switch (name) {
            case "writeFileDescriptor" -> "write to a standard stream's file descriptor, where the check's verdicts go";
            case "setIO" -> "replace System.out, System.err or System.in";
            case "suppressAccessChecks" -> "reach private members by reflection";
            case "createClassLoader" -> "make a class loader";
            case "getClassLoader" -> "reach a class loader it was not given";
            case "shutdownHooks" -> "add a shutdown hook";
            case "setSecurityManager" -> "replace the security manager";
            default -> name.startsWith("loadLibrary.") ? "load native code" : "use " + p;
        };
    }
}
