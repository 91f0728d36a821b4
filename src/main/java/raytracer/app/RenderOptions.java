package raytracer.app;

import java.nio.file.Files;
import java.nio.file.Path;

/** The render command's options, parsed and checked before any work is done. */
public final class RenderOptions {

    static final String USAGE = "usage: java -jar raytracer.jar [--model FILE] [-o|--output FILE] [--width N]"
            + " [--height N] [-s|--supersample N] [--adaptive] [-t|--threads N] [--engine compiled|course] [--quiet]"
            + " [--window]"
            + " [--help]";

    static final String HELP = USAGE + "\n\n"
            + "Renders the course's reference scene to a PNG.\n\n"
            + "  --model FILE          OBJ model in the bunny's place (default: the bundled " + "pebble model)\n"
            + "  -o, --output FILE     PNG to write (default: render.png); replaced only when complete\n"
            + "  --width N             image width in pixels (default: 640)\n"
            + "  --height N            image height in pixels (default: 480)\n"
            + "  -s, --supersample N   N x N samples per pixel (default: 2)\n"
            + "  --adaptive            take a pixel's other samples only where its 4 corner samples differ\n"
            + "                        (by more than 2 of 255 levels); saves time from -s 3 on\n"
            + "  -t, --threads N       render threads (default: all cores)\n"
            + "  --engine E            compiled (default): the scene compiled into flat arrays, the model as one\n"
            + "                        mesh; course: the course's object graph and BVH, traced object by object\n"
            + "  --quiet               no progress bar (it only appears on a terminal anyway)\n"
            + "  --window              also show the picture in a window, when a display exists\n"
            + "  --help                show this help\n\n"
            + "Exit codes: 0 done, 1 rendering failed, 2 bad command line or input.";

    /** Beyond this many samples an image takes longer than anyone waits for a course scene. */
    private static final long MAX_SAMPLES = 1L << 32;
    private static final int MAX_SIDE = 1 << 15;

    String model;
    Path output = Path.of("render.png");
    int width = 640, height = 480, superSample = 2;
    int threads = Runtime.getRuntime().availableProcessors();
    boolean window, help, quiet, adaptive;
    boolean courseEngine;

    private RenderOptions() {
    }

    public static RenderOptions parse(final String... args) throws UsageException {
        final RenderOptions o = new RenderOptions();
        for (int i = 0; i < args.length; i++) {
            final String arg = args[i];
            switch (arg) {
                case "--model":
                    o.model = value(args, ++i, arg);
                    break;
                case "-o":
                case "--output":
                    o.output = Path.of(value(args, ++i, arg));
                    break;
                case "--width":
                    o.width = positive(args, ++i, arg, MAX_SIDE);
                    break;
                case "--height":
                    o.height = positive(args, ++i, arg, MAX_SIDE);
                    break;
                case "-s":
                case "--supersample":
                    o.superSample = positive(args, ++i, arg, 64);
                    break;
                case "-t":
                case "--threads":
                    o.threads = positive(args, ++i, arg, 1024);
                    break;
                case "--window":
                    o.window = true;
                    break;
                case "--quiet":
                    o.quiet = true;
                    break;
                case "--adaptive":
                    o.adaptive = true;
                    break;
                case "--engine":
                    final String engine = value(args, ++i, arg);
                    if (!engine.equals("compiled") && !engine.equals("course"))
                        throw new UsageException("option '--engine' takes 'compiled' or 'course', got '" + engine + "'");
                    o.courseEngine = engine.equals("course");
                    break;
                case "-h":
                case "--help":
                    o.help = true;
                    break;
                default:
                    throw new UsageException("unknown option '" + arg + "' (see --help)");
            }
        }
        final long samples = (long) o.width * o.height * o.superSample * o.superSample;
        if (samples > MAX_SAMPLES)
            throw new UsageException("the image " + o.width + "x" + o.height + " at supersample " + o.superSample
                    + " needs " + samples + " samples, more than the limit of " + MAX_SAMPLES);
        if (!o.help)
            o.checkFiles();
        return o;
    }

    private void checkFiles() throws UsageException {
        if (model != null && !Files.isReadable(Path.of(model)))
            throw new UsageException("cannot read the model '" + model + "': "
                    + (Files.exists(Path.of(model)) ? "permission denied" : "no such file"));
        if (model != null && Files.isDirectory(Path.of(model)))
            throw new UsageException("the model '" + model + "' is a directory, not an OBJ file");
        final Path dir = output.toAbsolutePath().getParent();
        if (!Files.isDirectory(dir))
            throw new UsageException("cannot write '" + output + "': the directory " + dir + " does not exist");
        if (Files.isDirectory(output))
            throw new UsageException("cannot write '" + output + "': it is a directory");
        if (!Files.isWritable(dir))
            throw new UsageException("cannot write '" + output + "': the directory " + dir + " is not writable");
    }

    private static String value(final String[] args, final int i, final String option) throws UsageException {
        if (i >= args.length)
            throw new UsageException("option '" + option + "' needs a value");
        return args[i];
    }

    private static int positive(final String[] args, final int i, final String option, final int max)
            throws UsageException {
        final String text = value(args, i, option);
        final int n;
        try {
            n = Integer.parseInt(text);
        } catch (final NumberFormatException e) {
            throw new UsageException("option '" + option + "' needs a whole number, got '" + text + "'");
        }
        if (n <= 0 || n > max)
            throw new UsageException("option '" + option + "' must be between 1 and " + max + ", got " + n);
        return n;
    }
}
