package raytracer.core.def;

import raytracer.app.Cli;
import raytracer.app.RenderCommand;

/**
 * Renders the course's reference scene to a PNG (the course opened a window; {@code --window} still
 * does). Run with {@code --help} for the options.
 */
public class Main {

    public Main() {
    }

    public static void main(final String[] args) {
        final int code = Cli.runAsProcess(args);
        // Exiting only on failure lets an open --window keep the program alive.
        if (code != RenderCommand.OK)
            System.exit(code);
    }
}
