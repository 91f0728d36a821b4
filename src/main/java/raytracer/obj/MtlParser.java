package raytracer.obj;

import java.nio.charset.StandardCharsets;
import java.util.ArrayList;
import java.util.Collections;
import java.util.List;
import java.util.Locale;
import java.util.Map;
import java.util.TreeMap;
import java.util.regex.Matcher;
import java.util.regex.Pattern;

/**
 * Reads a Wavefront material library (MTL) as exporters write it: {@code newmtl} names a material,
 * which takes {@code Kd}, {@code Ka}, {@code Ks} (1 or 3 numbers, 0 or more; a colour's channels
 * are clamped to 1 where it is used), {@code Ns} (0 or more), {@code d} or {@code Tr} (opacity, or its complement, from 0 to 1), {@code illum} (0 to 10)
 * and {@code map_Kd} (an image file, after any options); keywords in any case. Everything else
 * ({@code Ni}, {@code Ke}, other maps, spectral colours, map options, comments) is counted and left
 * out. A number that is not a plain decimal, or out of its range, is an error naming the file and
 * line ({@link ObjSyntaxException}), never a number cut short.
 */
public final class MtlParser {

    /**
     * A material as its library describes it; a colour absent from it is null, an absent Ns NaN, an
     * absent d 1 (opaque), an absent illum −1, an absent map_Kd null.
     *
     * @param line    where its newmtl stands
     * @param texture the map_Kd image file as written, with the line it stands on
     */
    public record Material(String name, int line, float[] kd, float[] ka, float[] ks, float ns, float dissolve,
            int illum, MaterialUse.Named texture) {
    }

    /** The materials in the file's order, and the statements left out, counted by keyword. */
    public record Result(List<Material> materials, Map<String, Integer> ignored) {

        /** "2 Ni, 1 map_Bump", or "" when nothing was left out. */
        public String describeIgnored() {
            return ObjParser.counted(ignored);
        }
    }

    private static final Pattern DECIMAL = Pattern.compile("[+-]?(\\d+\\.?\\d*|\\.\\d+)([eE][+-]?\\d+)?");
    private static final Pattern FIELD = Pattern.compile("\\S+");
    /** map_Kd's options and how many values each takes (the ones of up to 3 take numbers only). */
    private static final Map<String, Integer> MAP_OPTIONS = Map.ofEntries(Map.entry("-blendu", 1),
            Map.entry("-blendv", 1), Map.entry("-bm", 1), Map.entry("-boost", 1), Map.entry("-cc", 1),
            Map.entry("-clamp", 1), Map.entry("-imfchan", 1), Map.entry("-mm", 2), Map.entry("-o", 3),
            Map.entry("-s", 3), Map.entry("-t", 3), Map.entry("-texres", 1));

    private final String source;
    private final List<Material> materials = new ArrayList<>();
    private final Map<String, Integer> ignored = new TreeMap<>();
    private String text;
    private int line;
    // The material being read.
    private String name;
    private int nameLine, illum;
    private float[] kd, ka, ks;
    private float ns, dissolve;
    private MaterialUse.Named texture;

    private MtlParser(final String source) {
        this.source = source;
    }

    /** Parses the library's bytes; source names it in messages. */
    public static Result read(final byte[] bytes, final String source) {
        final MtlParser p = new MtlParser(source);
        final String all = new String(bytes, StandardCharsets.UTF_8);
        final String[] lines = (all.startsWith("\uFEFF") ? all.substring(1) : all).split("\r\n|\r|\n", -1);
        for (int i = 0; i < lines.length; i++) {
            p.line = i + 1;
            p.text = lines[i];
            p.statement();
        }
        p.finish();
        return new Result(List.copyOf(p.materials), Collections.unmodifiableMap(p.ignored));
    }

    private void statement() {
        for (int i = 0; i < text.length(); i++)
            if (text.charAt(i) < ' ' && text.charAt(i) != '\t' && text.charAt(i) != '\f')
                throw error("byte 0x" + Integer.toHexString(text.charAt(i)) + " is not text: is this an MTL file?");
        final int hash = text.indexOf('#');
        final String body = hash < 0 ? text : text.substring(0, hash);
        final List<String> fields = new ArrayList<>();
        final List<Integer> starts = new ArrayList<>();
        final Matcher m = FIELD.matcher(body);
        while (m.find()) {
            fields.add(m.group());
            starts.add(m.start());
        }
        if (fields.isEmpty())
            return;
        final String keyword = fields.get(0);
        final String key = keyword.toLowerCase(Locale.ROOT);
        if (key.equals("newmtl")) {
            finish();
            name = body.substring(keyword.length() + starts.get(0)).strip();
            if (name.isEmpty())
                throw error("newmtl needs a name");
            nameLine = line;
            kd = ka = ks = null;
            ns = Float.NaN;
            dissolve = 1;
            illum = -1;
            texture = null;
            return;
        }
        if (name == null) {
            ignored.merge(keyword + " before any newmtl", 1, Integer::sum);
            return;
        }
        final List<String> args = fields.subList(1, fields.size());
        switch (key) {
            case "kd":
            case "ka":
            case "ks": {
                if (!args.isEmpty() && (args.get(0).equalsIgnoreCase("spectral") || args.get(0).equalsIgnoreCase("xyz"))) {
                    ignored.merge(keyword + " " + args.get(0), 1, Integer::sum);
                    return;
                }
                final float[] c = colour(keyword, args);
                if (key.equals("kd"))
                    kd = c;
                else if (key.equals("ka"))
                    ka = c;
                else
                    ks = c;
                return;
            }
            case "ns":
                ns = single(keyword, args, 0, Float.POSITIVE_INFINITY, "0 or more");
                return;
            case "d":
                dissolve = single(keyword, args.isEmpty() || !args.get(0).equalsIgnoreCase("-halo") ? args
                        : args.subList(1, args.size()), 0, 1, "from 0 to 1");
                return;
            case "tr":
                dissolve = 1 - single(keyword, args, 0, 1, "from 0 to 1");
                return;
            case "illum": {
                final float i = single(keyword, args, 0, 10, "a whole number from 0 to 10");
                if (i != Math.rint(i))
                    throw error("illum should be a whole number from 0 to 10, found " + args.get(0));
                illum = (int) i;
                return;
            }
            case "map_kd":
                texture(keyword, fields, starts, body);
                return;
            default:
                ignored.merge(keyword, 1, Integer::sum);
        }
    }

    /** map_Kd [options] file: the options are counted and left out, the rest of the line is the file. */
    private void texture(final String keyword, final List<String> fields, final List<Integer> starts,
            final String body) {
        int i = 1;
        while (i < fields.size() && MAP_OPTIONS.containsKey(fields.get(i).toLowerCase(Locale.ROOT))) {
            final String option = fields.get(i);
            final int most = MAP_OPTIONS.get(option.toLowerCase(Locale.ROOT));
            ignored.merge(keyword + " " + option, 1, Integer::sum);
            i++;
            if (most == 3)
                for (int k = 0; k < 3 && i < fields.size() - 1 && DECIMAL.matcher(fields.get(i)).matches(); k++)
                    i++;
            else
                i += most;
        }
        if (i >= fields.size())
            throw error(keyword + " needs an image file");
        texture = new MaterialUse.Named(body.substring(starts.get(i)).strip(), line);
    }

    private float[] colour(final String keyword, final List<String> args) {
        if (args.size() != 1 && args.size() != 3)
            throw error(keyword + " needs 1 or 3 numbers, found " + args.size());
        final float[] c = new float[3];
        for (int k = 0; k < 3; k++)
            c[k] = number(args.get(Math.min(k, args.size() - 1)), 0, Float.POSITIVE_INFINITY,
                    keyword + " should be 0 or more");
        return c;
    }

    private float single(final String keyword, final List<String> args, final float lo, final float hi,
            final String range) {
        if (args.size() != 1)
            throw error(keyword + " needs 1 number, found " + args.size());
        return number(args.get(0), lo, hi, keyword + " should be " + range);
    }

    private float number(final String field, final float lo, final float hi, final String range) {
        if (!DECIMAL.matcher(field).matches())
            throw error("\"" + field + "\" is not a number");
        final float f = Float.parseFloat(field);
        if (!(f >= lo && f <= hi))
            throw error(range + ", found " + field);
        return f;
    }

    /** Ends the material being read, if any. */
    private void finish() {
        if (name != null)
            materials.add(new Material(name, nameLine, kd, ka, ks, ns, dissolve, illum, texture));
        name = null;
    }

    private ObjSyntaxException error(final String problem) {
        final String shown = text.strip();
        return new ObjSyntaxException(source, line, problem, shown.length() > 80 ? shown.substring(0, 80) : shown);
    }
}
