/**
 * The command line: {@link raytracer.app.Cli} parses the commands ({@code render}, {@code info},
 * {@code check}, {@code bench}) with picocli and runs them; each command is a class of its own. The
 * course's {@code raytracer.core.def.Main} hands its arguments here. Usage errors end with exit code
 * 2 and one line that names the bad input; nothing a user had is overwritten by a failed run.
 */
package raytracer.app;
