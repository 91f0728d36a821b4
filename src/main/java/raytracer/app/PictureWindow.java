package raytracer.app;

import java.awt.AWTError;
import java.awt.GraphicsEnvironment;
import java.io.IOException;
import java.io.PrintStream;
import java.nio.file.Path;

import javax.imageio.ImageIO;
import javax.swing.ImageIcon;
import javax.swing.JFrame;
import javax.swing.JLabel;
import javax.swing.SwingUtilities;
import javax.swing.WindowConstants;

/** The picture in a window, as the course showed it; one line on err where no display can be reached. */
final class PictureWindow {

    private PictureWindow() {
    }

    static void show(final Path image, final PrintStream err) {
        try {
            if (GraphicsEnvironment.isHeadless()
                    || GraphicsEnvironment.getLocalGraphicsEnvironment().getScreenDevices().length == 0) {
                err.println("raytracer: no display, so no window; the picture is in " + image);
                return;
            }
        } catch (final AWTError | UnsatisfiedLinkError | InternalError e) {
            // A display is named (DISPLAY) but cannot be reached.
            err.println("raytracer: no display (" + e.getMessage() + "), so no window; the picture is in " + image);
            return;
        }
        SwingUtilities.invokeLater(() -> {
            try {
                final JFrame frame = new JFrame("raytracer: " + image);
                frame.setDefaultCloseOperation(WindowConstants.DISPOSE_ON_CLOSE);
                frame.add(new JLabel(new ImageIcon(ImageIO.read(image.toFile()))));
                frame.pack();
                frame.setVisible(true);
            } catch (final IOException e) {
                err.println("raytracer: cannot show " + image + ": " + e.getMessage());
            }
        });
    }
}
