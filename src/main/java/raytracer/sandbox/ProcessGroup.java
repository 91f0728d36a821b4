package raytracer.sandbox;

import java.io.IOException;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.stream.Stream;

/**
 * A sandbox JVM's process group on Linux: started through {@code setsid}, the JVM leads a group of its
 * own, and every process it starts stays in that group unless it leaves on purpose, even once its
 * parent has ended and it is no descendant any more. Ending the group ends them all. Elsewhere (no
 * setsid, no /proc) there is no group, and only the descendants are ended.
 */
final class ProcessGroup {

    static final String SETSID = "/usr/bin/setsid";
    static final boolean AVAILABLE = Files.isExecutable(Path.of(SETSID)) && Files.isDirectory(Path.of("/proc/self"));

    private ProcessGroup() {
    }

    /** Kills every process of the group the process leads, itself last. */
    static void end(final long leader) {
        if (!AVAILABLE)
            return;
        try (Stream<Path> procs = Files.list(Path.of("/proc"))) {
            procs.map(p -> p.getFileName().toString()).filter(n -> n.chars().allMatch(Character::isDigit))
                    .mapToLong(Long::parseLong).filter(pid -> pid != leader && group(pid) == leader)
                    .forEach(pid -> ProcessHandle.of(pid).ifPresent(ProcessHandle::destroyForcibly));
        } catch (final IOException e) {
            // No /proc to read: the descendants were ended already.
        }
    }

    /** The process group of a process, from /proc/PID/stat (fields after the command's closing parenthesis); -1 if gone. */
    private static long group(final long pid) {
        try {
            final String stat = Files.readString(Path.of("/proc", Long.toString(pid), "stat"));
            final String[] fields = stat.substring(stat.lastIndexOf(')') + 2).split(" ");
            return Long.parseLong(fields[2]);
        } catch (final IOException | RuntimeException e) {
            return -1;
        }
    }
}
