package raytracer.sandbox;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.util.concurrent.CountDownLatch;
import java.util.function.Predicate;

import org.junit.jupiter.api.Tag;
import org.junit.jupiter.api.Test;

/** Where threads are, as a time-out reports them: looping, waiting, deadlocked, or busy elsewhere. */
@Tag("project")
class StuckThreadsTest {

    /** The "submission": the nested classes of this test. */
    private static final Predicate<String> SUBMITTED = name -> name.startsWith(StuckThreadsTest.class.getName() + "$");

    private static volatile boolean stop;

    static final class Spinner {
        static void spin() {
            while (!stop)
                Thread.onSpinWait();
        }
    }

    static final class Waiter {
        static void await(final CountDownLatch latch) throws InterruptedException {
            latch.await();
        }
    }

    static final class Locker {
        static void both(final Object first, final Object second, final CountDownLatch ready) throws InterruptedException {
            synchronized (first) {
                ready.countDown();
                ready.await();
                synchronized (second) {
                    first.notify();
                }
            }
        }
    }

    private static Thread start(final ThreadGroup group, final Runnable r) throws InterruptedException {
        final Thread t = new Thread(group, r, "task");
        t.setDaemon(true);
        t.start();
        Thread.sleep(100);
        return t;
    }

    @Test
    void sample_threadInALoop_isNamedAtItsLine() throws Exception {
        stop = false;
        final ThreadGroup group = new ThreadGroup("spin");
        start(group, Spinner::spin);
        try {
            final StuckThreads.Report report = StuckThreads.sample(group, SUBMITTED);

            assertEquals(StuckThreads.Kind.LOOPS, report.kind(), report.text());
            assertTrue(report.text().startsWith("your code loops or is very slow at StuckThreadsTest$Spinner.spin "
                    + "(StuckThreadsTest.java:"), report.text());
            assertTrue(!report.kind().mayOnlyBeSlow());
        } finally {
            stop = true;
        }
    }

    @Test
    void sample_threadThatWaits_saysWhereAndThatNothingRuns() throws Exception {
        final CountDownLatch never = new CountDownLatch(1);
        final ThreadGroup group = new ThreadGroup("wait");
        start(group, () -> {
            try {
                Waiter.await(never);
            } catch (final InterruptedException e) {
                Thread.currentThread().interrupt();
            }
        });
        try {
            final StuckThreads.Report report = StuckThreads.sample(group, SUBMITTED);

            assertEquals(StuckThreads.Kind.WAITS, report.kind(), report.text());
            assertTrue(report.text().startsWith("your code waits at StuckThreadsTest$Waiter.await (StuckThreadsTest.java:"),
                    report.text());
            assertTrue(report.text().endsWith("and none of it runs"), report.text());
        } finally {
            never.countDown();
        }
    }

    @Test
    void sample_twoThreadsHoldingEachOthersLock_isADeadlock() throws Exception {
        final Object a = new Object(), b = new Object();
        final CountDownLatch ready = new CountDownLatch(2);
        final ThreadGroup group = new ThreadGroup("deadlock");
        final Runnable ab = () -> lockQuietly(a, b, ready), ba = () -> lockQuietly(b, a, ready);
        start(group, ab);
        start(group, ba);

        final StuckThreads.Report report = StuckThreads.sample(group, SUBMITTED);

        assertEquals(StuckThreads.Kind.DEADLOCK, report.kind(), report.text());
        assertTrue(report.text().contains("waits at StuckThreadsTest$Locker.both (StuckThreadsTest.java:"), report.text());
    }

    private static void lockQuietly(final Object first, final Object second, final CountDownLatch ready) {
        try {
            Locker.both(first, second, ready);
        } catch (final InterruptedException e) {
            Thread.currentThread().interrupt();
        }
    }

    @Test
    void sample_noThreadInTheSubmissionsCode_isElsewhere() throws Exception {
        final ThreadGroup group = new ThreadGroup("empty");

        final StuckThreads.Report report = StuckThreads.sample(group, SUBMITTED);

        assertEquals(StuckThreads.Kind.ELSEWHERE, report.kind(), report.text());
        assertTrue(report.kind().mayOnlyBeSlow());
    }

    @Test
    void report_encodedAndDecoded_isTheSame() {
        final StuckThreads.Report r = new StuckThreads.Report(StuckThreads.Kind.BUSY, "your code is busy at A.b (A.java:3)");

        assertEquals(r, StuckThreads.Report.decode(r.encode()));
    }
}
