package raytracer.sandbox;

import java.io.IOException;
import java.io.InputStream;
import java.io.UncheckedIOException;
import java.net.MalformedURLException;
import java.net.URL;
import java.security.AccessControlException;
import java.security.AccessController;
import java.security.AllPermission;
import java.security.CodeSigner;
import java.security.CodeSource;
import java.security.Permissions;
import java.security.PrivilegedActionException;
import java.security.PrivilegedExceptionAction;
import java.security.ProtectionDomain;
import java.util.Collections;
import java.util.Enumeration;
import java.util.Map;
import java.util.Set;
import java.util.concurrent.ConcurrentHashMap;

/**
 * One task's view of the classes: the submission's impl classes and helpers, and every other class of the
 * tool (the course's framework, the checks, the engine), all defined here afresh, so that no static state
 * lives from one task into the next and the submission's classes link with the framework's in the same
 * packages, as they do on the course's class path. The JDK's classes and the tool's libraries come from
 * the parent.
 *
 * <p>What the submission does not have is not filled in: an impl class it lacks (or that did not
 * compile) is a {@link MissingClassException}, never the tool's own. Its copies of framework classes and
 * classes named like the tool's are not loaded. Classes from the submission get the submission's
 * protection domain, whose permissions {@link Confinement} chooses; the tool's get all permissions.
 * Code of the submission that asks this loader by name for a class of the tool's own packages gets
 * nothing: the security manager stops the JVM's own resolution of such names by package access.
 */
public final class SandboxLoader extends ClassLoader {

    static {
        registerAsParallelCapable();
    }

    private static final StackWalker WALKER = StackWalker.getInstance(StackWalker.Option.RETAIN_CLASS_REFERENCE);

    /** The submission's classes; null when the tool grades itself (its impl classes are then its own). */
    private final ClassSource submission;
    private final ProtectionDomain submissionDomain;
    /** Why an impl class the submission lacks is missing, by class name: it did not compile, and how. */
    private final Map<String, String> notCompiled;
    /** The tool's protection domain for each place its classes come from (a jar, a folder). */
    private final Map<String, ProtectionDomain> toolDomains = new ConcurrentHashMap<>();
    /** The classes defined here from the submission. */
    private final Set<String> fromSubmission = ConcurrentHashMap.newKeySet();

    /**
     * @param tool        the loader of the tool's own classes and libraries (the JVM's class path)
     * @param submission  the submission's classes, or null for the tool itself
     * @param permissions what the submission's code may do
     * @param notCompiled the impl classes whose sources did not compile, each with the sentence that says so
     */
    public SandboxLoader(final ClassLoader tool, final ClassSource submission, final Permissions permissions,
            final Map<String, String> notCompiled) {
        super("submission", tool);
        this.submission = submission;
        this.notCompiled = Map.copyOf(notCompiled);
        try {
            this.submissionDomain = submission == null ? null
                    : new ProtectionDomain(new CodeSource(submission.location().toUri().toURL(), (CodeSigner[]) null),
                            permissions);
        } catch (final MalformedURLException e) {
            throw new IllegalArgumentException(e);
        }
    }

    /** Whether the class was defined here from the submission. */
    public boolean isSubmitted(final Class<?> c) {
        return c.getClassLoader() == this && fromSubmission.contains(c.getName());
    }

    /** Whether the class of that name was defined here from the submission. */
    public boolean isSubmittedName(final String className) {
        return fromSubmission.contains(className);
    }

    @Override
    protected Class<?> loadClass(final String name, final boolean resolve) throws ClassNotFoundException {
        if (name.startsWith("raytracer.") && !name.startsWith("raytracer.sandbox.") && !isCoursePackage(name)
                && askedBySubmission())
            throw refused(name);
        synchronized (getClassLoadingLock(name)) {
            Class<?> c = findLoadedClass(name);
            if (c == null)
                c = privileged(name);
            if (resolve)
                resolveClass(c);
            return c;
        }
    }

    /** The refusal of a tool's class to the submission's code, told as the security manager tells its own. */
    @SuppressWarnings("removal")
    private static ClassNotFoundException refused(final String name) {
        final String pkg = CourseLayout.packageOf(name);
        return new ClassNotFoundException(name + ": the tool's own classes are not for submissions",
                new AccessControlException("access denied", new RuntimePermission("accessClassInPackage."
                        + pkg)));
    }

    private static boolean isCoursePackage(final String name) {
        return CourseLayout.PACKAGES.contains(CourseLayout.packageOf(name));
    }

    /** Reading class files needs rights the submission's code on the stack may lack. */
    @SuppressWarnings("removal")
    private Class<?> privileged(final String name) throws ClassNotFoundException {
        try {
            return AccessController.doPrivileged((PrivilegedExceptionAction<Class<?>>) () -> locate(name));
        } catch (final PrivilegedActionException e) {
            if (e.getException() instanceof ClassNotFoundException notFound)
                throw notFound;
            throw new ClassNotFoundException(name, e.getException());
        }
    }

    private Class<?> locate(final String name) throws ClassNotFoundException, IOException {
        final String path = name.replace('.', '/') + ".class";
        // The sandbox's own classes are shared with the JVM that runs the tasks.
        if (!name.startsWith("raytracer.") || name.startsWith("raytracer.sandbox.")) {
            try {
                return getParent().loadClass(name);
            } catch (final ClassNotFoundException e) {
                final byte[] own = submission == null ? null : submission.read(path);
                if (own == null || ClassRole.of(name, this::toolHas) != ClassRole.OWN)
                    throw e;
                return fromSubmission(name, own);
            }
        }
        if (submission != null) {
            final ClassRole role = ClassRole.of(name, this::toolHas);
            if (role == ClassRole.IMPL) {
                final byte[] bytes = submission.read(path);
                if (bytes != null)
                    return fromSubmission(name, bytes);
                final String error = notCompiled.get(CourseLayout.topLevel(name));
                throw new MissingClassException(error != null ? error
                        : CourseLayout.simpleName(name) + " is missing from the submission");
            }
            if (role == ClassRole.OWN && submission.has(name))
                return fromSubmission(name, submission.read(path));
        }
        return fromTool(name, path);
    }

    private Class<?> fromSubmission(final String name, final byte[] bytes) {
        final Class<?> c = defineClass(name, bytes, 0, bytes.length, submissionDomain);
        fromSubmission.add(name);
        return c;
    }

    /** A class of the tool, defined here from the bytes its own loader finds. */
    private Class<?> fromTool(final String name, final String path) throws ClassNotFoundException, IOException {
        final URL url = getParent().getResource(path);
        if (url == null)
            throw new ClassNotFoundException(name);
        final byte[] bytes;
        try (InputStream in = url.openStream()) {
            bytes = in.readAllBytes();
        }
        return defineClass(name, bytes, 0, bytes.length, toolDomain(url, path));
    }

    /** All permissions, under the code source the class came from (the tool's jar or class folder). */
    private ProtectionDomain toolDomain(final URL url, final String path) {
        final String s = url.toString();
        final String where = s.startsWith("jar:") ? s.substring(4, s.indexOf("!/")) : s.substring(0, s.length() - path.length());
        return toolDomains.computeIfAbsent(where, w -> {
            final Permissions all = new Permissions();
            all.add(new AllPermission());
            try {
                return new ProtectionDomain(new CodeSource(new URL(w), (CodeSigner[]) null), all);
            } catch (final MalformedURLException e) {
                throw new IllegalStateException(e);
            }
        });
    }

    private boolean toolHas(final String nameOrPackage) {
        return ClassRole.toolHas(getParent(), nameOrPackage);
    }

    /**
     * Whether the class this loader is asked for was asked for by the submission's code: the first frame
     * below the loader's own (and the JDK's class lookup) is a class defined here from the submission.
     */
    private boolean askedBySubmission() {
        if (submission == null)
            return false;
        return WALKER.walk(frames -> frames.map(StackWalker.StackFrame::getDeclaringClass)
                .filter(c -> c != SandboxLoader.class && c != ClassLoader.class && c != Class.class)
                .findFirst().map(this::isSubmitted).orElse(false));
    }

    /** The submission's own files (not under META-INF: no service of the submission's is ever found). */
    @Override
    protected URL findResource(final String name) {
        if (submission == null || name.startsWith("META-INF/") || name.startsWith("/"))
            return null;
        try {
            return submission.url(name);
        } catch (final MalformedURLException e) {
            throw new UncheckedIOException(e);
        }
    }

    @Override
    protected Enumeration<URL> findResources(final String name) {
        final URL url = findResource(name);
        return url == null ? Collections.emptyEnumeration() : Collections.enumeration(Set.of(url));
    }
}
