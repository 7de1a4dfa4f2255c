package org.teddyx.e2e;

import java.io.IOException;
import java.nio.charset.StandardCharsets;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.List;
import java.util.Map;
import java.util.concurrent.TimeUnit;

/** Runs a fresh JVM (the one running the tests) and captures what it prints. */
final class ChildJvm {
    record Result(int status, String out, String err) { }

    private ChildJvm() {}

    /** The packaged application jar the build made. */
    static Path appJar() {
        Path jar = Path.of(System.getProperty("teddyx.appJar"));
        if (!java.nio.file.Files.isRegularFile(jar)) {
            throw new AssertionError("app jar not built: " + jar);
        }
        return jar;
    }

    static Result run(List<String> jvmAndMainArgs, Map<String, String> env, long timeoutSeconds)
            throws IOException, InterruptedException {
        List<String> cmd = new ArrayList<>();
        cmd.add(Path.of(System.getProperty("java.home"), "bin", "java").toString());
        cmd.addAll(jvmAndMainArgs);
        ProcessBuilder pb = new ProcessBuilder(cmd);
        pb.environment().putAll(env);
        Path errFile = java.nio.file.Files.createTempFile("child", ".err");
        pb.redirectError(errFile.toFile());
        Process p = pb.start();
        p.getOutputStream().close();
        byte[] out = p.getInputStream().readAllBytes();
        if (!p.waitFor(timeoutSeconds, TimeUnit.SECONDS)) {
            p.destroyForcibly();
            throw new AssertionError("child JVM did not finish in " + timeoutSeconds + " s: " + cmd);
        }
        String err = java.nio.file.Files.readString(errFile, StandardCharsets.UTF_8);
        java.nio.file.Files.delete(errFile);
        return new Result(p.exitValue(), new String(out, StandardCharsets.UTF_8), err);
    }
}
