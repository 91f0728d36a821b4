package raytracer;

import static org.junit.jupiter.api.Assertions.assertTrue;
import static org.junit.jupiter.api.Assumptions.assumeTrue;

import java.io.IOException;
import java.lang.reflect.Constructor;
import java.lang.reflect.Executable;
import java.lang.reflect.Field;
import java.lang.reflect.Method;
import java.lang.reflect.Modifier;
import java.lang.reflect.Type;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.Arrays;
import java.util.List;
import java.util.stream.Collectors;

import org.junit.jupiter.api.Test;

/**
 * Every class and member of the course API ({@code ../shared/api-signatures.txt}, javap format)
 * exists here with the same modifiers, types and exceptions.
 */
class ApiSignaturesTest {

    private static final Path SIGNATURES = Path.of("../shared/api-signatures.txt");

    @Test
    void everyListedSignature_existsWithTheSameShape() throws IOException {
        assumeTrue(Files.exists(SIGNATURES), "skipped: " + SIGNATURES + " is absent (it lives outside the repository)");
        final List<String> problems = new ArrayList<>();
        Class<?> current = null;
        int members = 0;
        for (final String raw : Files.readAllLines(SIGNATURES)) {
            final String line = raw.strip();
            if (line.isEmpty() || line.equals("}"))
                continue;
            if (line.endsWith("{")) {
                current = checkClass(line, problems);
            } else if (current != null) {
                members++;
                if (!memberExists(current, line.substring(0, line.length() - 1)))
                    problems.add(current.getName() + ": missing or different: " + line);
            }
        }
        assertTrue(members > 150, "only " + members + " members were read from " + SIGNATURES);
        assertTrue(problems.isEmpty(), String.join("\n", problems));
    }

    /** Loads the declared class and checks its kind, visibility and supertypes. */
    private static Class<?> checkClass(final String line, final List<String> problems) {
        final String head = stripGenerics(line.substring(0, line.length() - 1)).strip();
        final List<String> words = Arrays.asList(head.split("\\s+"));
        final int kindAt = words.contains("interface") ? words.indexOf("interface") : words.indexOf("class");
        final String name = words.get(kindAt + 1);
        final Class<?> c;
        try {
            c = Class.forName(name);
        } catch (final ClassNotFoundException e) {
            problems.add("missing class " + name);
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
        for (final Field f : c.getDeclaredFields())
            if (describe(f).equals(normal))
                return true;
        for (final Method m : c.getDeclaredMethods())
            if (describe(m, true).equals(normal) || describe(m, false).equals(normal))
                return true;
        for (final Constructor<?> k : c.getDeclaredConstructors())
            if (describe(k, true).equals(normal) || describe(k, false).equals(normal))
                return true;
        return false;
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
