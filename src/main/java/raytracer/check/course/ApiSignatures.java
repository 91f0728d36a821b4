package raytracer.check.course;

import java.io.BufferedReader;
import java.io.IOException;
import java.io.InputStream;
import java.io.InputStreamReader;
import java.io.UncheckedIOException;
import java.lang.reflect.Constructor;
import java.lang.reflect.Executable;
import java.lang.reflect.Field;
import java.lang.reflect.Method;
import java.lang.reflect.Modifier;
import java.lang.reflect.Type;
import java.nio.charset.StandardCharsets;
import java.util.ArrayList;
import java.util.Arrays;
import java.util.List;
import java.util.stream.Collectors;

import raytracer.sandbox.MissingClassException;

/**
 * The course API as a list of classes and members in javap's format, and whether the classes
 * loaded here have every one of them with the same modifiers, types and exceptions. The list ships
 * in the jar ({@link #RESOURCE}), a copy of the course's {@code api-signatures.txt}.
 */
public final class ApiSignatures {

    public static final String RESOURCE = "/raytracer/check/api-signatures.txt";

    /** One class of the list: its declaration line and its members' lines, as javap writes them. */
    public record Declared(String header, List<String> members) {

        /** The binary class name, e.g. {@code raytracer.core.Hit$No}. */
        public String className() {
            final List<String> words = words(header);
            return words.get(kindIndex(words) + 1);
        }

        /** The package, e.g. {@code raytracer.core}. */
        public String packageName() {
            final String name = className();
            return name.substring(0, name.lastIndexOf('.'));
        }

        /**
         * What differs from the list in the class as this JVM loads it: the class itself missing or
         * declared otherwise, and each member missing or with another signature. Empty when it all fits.
         */
        public List<String> problems() {
            return problems(Edition.BOTH);
        }

        /**
         * The problems an edition of the course would see when it compiles code against these classes: a
         * BVH need only have its edition's method of the two that differ, which its edition's BVHBase may
         * declare abstract, a member may declare fewer checked exceptions than listed (the 2020
         * skeleton's read(InputStream, ...) declared none), and a method may be final where the list's
         * is not.
         */
        public List<String> problems(final Edition edition) {
            final List<String> problems = new ArrayList<>();
            final Class<?> c = checkClass(this, problems);
            if (c != null)
                for (final String m : members) {
                    final String signature = m.substring(0, m.length() - 1);
                    if (!edition.requires(className(), signature) || memberExistsCompatibly(c, signature)
                            || edition.mayBeAbstract(className(), signature)
                                    && memberExistsCompatibly(c, signature.replaceFirst("^public ", "public abstract ")))
                        continue;
                    problems.add(className() + ": missing or different: " + m);
                }
            return problems;
        }
    }

    private ApiSignatures() {
    }

    /** The list shipped in the jar. */
    public static List<Declared> bundled() {
        try (InputStream in = ApiSignatures.class.getResourceAsStream(RESOURCE)) {
            if (in == null)
                throw new IllegalStateException("the API list " + RESOURCE + " is missing from the class path");
            return parse(new BufferedReader(new InputStreamReader(in, StandardCharsets.UTF_8)).lines().toList());
        } catch (final IOException e) {
            throw new UncheckedIOException(e);
        }
    }

    /** The classes of a list in javap's format, each with its members. */
    public static List<Declared> parse(final List<String> lines) {
        final List<Declared> classes = new ArrayList<>();
        String header = null;
        List<String> members = null;
        for (final String raw : lines) {
            final String line = raw.strip();
            if (line.isEmpty())
                continue;
            if (line.endsWith("{")) {
                header = line;
                members = new ArrayList<>();
            } else if (line.equals("}")) {
                if (header != null)
                    classes.add(new Declared(header, List.copyOf(members)));
                header = null;
            } else if (members != null) {
                members.add(line);
            }
        }
        return classes;
    }

    private static List<String> words(final String header) {
        return Arrays.asList(stripGenerics(header.substring(0, header.length() - 1)).strip().split("\\s+"));
    }

    private static int kindIndex(final List<String> words) {
        return words.contains("interface") ? words.indexOf("interface") : words.indexOf("class");
    }

    /** Loads the declared class and checks its kind, visibility and supertypes. */
    private static Class<?> checkClass(final Declared declared, final List<String> problems) {
        final List<String> words = words(declared.header());
        final int kindAt = kindIndex(words);
        final String name = declared.className();
        final Class<?> c;
        try {
            // Not initialised: a broken static initialiser is a behaviour problem, not an API one.
            c = Class.forName(name, false, ApiSignatures.class.getClassLoader());
        } catch (final ClassNotFoundException e) {
            final String why = MissingClassException.sentence(e);
            problems.add(why != null ? why : "missing class " + name);
            return null;
        } catch (final LinkageError e) {
            problems.add("class " + name + " cannot be loaded: " + e);
            return null;
        }
        final String expected = String.join(" ", words.subList(0, kindAt + 1));
        final String actual = (Modifier.toString(c.getModifiers() & ~Modifier.STATIC & ~Modifier.INTERFACE
                & (c.isInterface() ? ~Modifier.ABSTRACT : ~0)) + (c.isInterface() ? " interface" : " class")).strip();
        if (!expected.equals(actual))
            problems.add(name + " is declared '" + actual + "', the API says '" + expected + "'");
        final List<String> supertypes = new ArrayList<>();
        if (c.getSuperclass() != null)
            supertypes.add(c.getSuperclass().getName());
        for (final Class<?> i : c.getInterfaces())
            supertypes.add(i.getName());
        for (int i = kindAt + 2; i < words.size(); i++) {
            final String w = words.get(i).replace(",", "");
            if (!w.equals("extends") && !w.equals("implements") && !w.isEmpty() && !supertypes.contains(w))
                problems.add(name + " does not extend or implement " + w);
        }
        return c;
    }

    private static boolean memberExists(final Class<?> c, final String signature) {
        final String normal = signature.replaceAll("\\s+", " ");
        try {
            for (final Field f : c.getDeclaredFields())
                if (describe(f).equals(normal))
                    return true;
            for (final Method m : c.getDeclaredMethods())
                if (describe(m, true).equals(normal) || describe(m, false).equals(normal))
                    return true;
            for (final Constructor<?> k : c.getDeclaredConstructors())
                if (describe(k, true).equals(normal) || describe(k, false).equals(normal))
                    return true;
        } catch (final LinkageError e) {
            // A member whose types cannot be loaded is as good as missing.
            return false;
        }
        return false;
    }

    /**
     * A member of the signature, or a method or constructor that differs from it only in ways code
     * compiled against the signature cannot see: declaring some of its checked exceptions only, or
     * being {@code final} where the signature is not (as a solution's {@code public final Hit hit}).
     */
    private static boolean memberExistsCompatibly(final Class<?> c, final String signature) {
        if (memberExists(c, signature))
            return true;
        final int at = signature.indexOf(" throws ");
        final String head = (at < 0 ? signature : signature.substring(0, at)).replaceAll("\\s+", " ");
        final List<String> listed = at < 0 ? List.of()
                : Arrays.asList(signature.substring(at + " throws ".length()).split(",\\s*"));
        final boolean listedFinal = modifiers(head).contains("final");
        try {
            for (final Executable e : executables(c))
                for (final boolean generic : new boolean[] { true, false }) {
                    final String d = describe(e, generic);
                    final int t = d.indexOf(" throws ");
                    final String dHead = t < 0 ? d : d.substring(0, t);
                    final List<String> thrown = t < 0 ? List.of()
                            : Arrays.asList(d.substring(t + " throws ".length()).split(",\\s*"));
                    if ((listedFinal ? dHead : withoutFinal(dHead)).equals(head) && listed.containsAll(thrown))
                        return true;
                }
        } catch (final LinkageError e) {
            return false;
        }
        return false;
    }

    private static final List<String> MODIFIERS = List.of("public", "protected", "private", "abstract", "static",
            "final", "transient", "volatile", "synchronized", "native", "strictfp", "default");

    /** The leading modifier words of a member line. */
    private static List<String> modifiers(final String member) {
        final List<String> found = new ArrayList<>();
        for (final String w : member.split(" ")) {
            if (!MODIFIERS.contains(w))
                break;
            found.add(w);
        }
        return found;
    }

    private static String withoutFinal(final String member) {
        final List<String> mods = modifiers(member);
        if (!mods.contains("final"))
            return member;
        final String rest = member.substring(String.join(" ", mods).length()).strip();
        final List<String> kept = new ArrayList<>(mods);
        kept.remove("final");
        return (String.join(" ", kept) + " " + rest).strip();
    }

    private static List<Executable> executables(final Class<?> c) {
        final List<Executable> all = new ArrayList<>(Arrays.asList(c.getDeclaredMethods()));
        all.addAll(Arrays.asList(c.getDeclaredConstructors()));
        return all;
    }

    private static String describe(final Field f) {
        return (Modifier.toString(f.getModifiers()) + " " + f.getGenericType().getTypeName() + " " + f.getName()).strip();
    }

    /** The member as javap prints it, with generic or erased parameter types. */
    private static String describe(final Executable e, final boolean generic) {
        final Type[] params = generic ? e.getGenericParameterTypes() : e.getParameterTypes();
        final String args = Arrays.stream(params).map(Type::getTypeName).collect(Collectors.joining(", "));
        final String result = e instanceof Method
                ? (generic ? ((Method) e).getGenericReturnType() : ((Method) e).getReturnType()).getTypeName() + " "
                : "";
        final String name = e instanceof Method ? e.getName() : e.getDeclaringClass().getName();
        int modifiers = e.getModifiers();
        if (e.getDeclaringClass().isInterface() && e instanceof Method && !((Method) e).isDefault()
                && !Modifier.isStatic(modifiers))
            modifiers |= Modifier.ABSTRACT;
        final String exceptions = e.getExceptionTypes().length == 0 ? ""
                : " throws " + Arrays.stream(e.getExceptionTypes()).map(Class::getName).collect(Collectors.joining(", "));
        return (Modifier.toString(modifiers) + " " + result + name + "(" + args + ")" + exceptions).strip();
    }

    /** Removes every {@code <...>}, however nested. */
    private static String stripGenerics(final String s) {
        final StringBuilder b = new StringBuilder();
        int depth = 0;
        for (final char ch : s.toCharArray()) {
            if (ch == '<')
                depth++;
            else if (ch == '>')
                depth--;
            else if (depth == 0)
                b.append(ch);
        }
        return b.toString();
    }
}
