package volvis.bench;

import java.io.IOException;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.List;

/** The machine a bench ran on: cores, CPU model (from /proc/cpuinfo where there is one), Java and OS. */
public record MachineInfo(int cores, String cpuModel, String java, String os) {

    public static MachineInfo detect() {
        String cpu = "unknown";
        Path info = Path.of("/proc/cpuinfo");
        if (Files.isReadable(info)) {
            try {
                List<String> lines = Files.readAllLines(info);
                cpu = lines.stream().filter(l -> l.startsWith("model name")).map(l -> l.substring(l.indexOf(':') + 1).trim())
                        .findFirst().orElse(cpu);
            } catch (IOException e) {
                cpu = "unreadable (" + e.getMessage() + ")";
            }
        }
        String java = System.getProperty("java.vendor") + " " + System.getProperty("java.runtime.version", System.getProperty("java.version"))
                + " (" + System.getProperty("java.vm.name") + ")";
        String os = System.getProperty("os.name") + " " + System.getProperty("os.version") + " " + System.getProperty("os.arch");
        return new MachineInfo(Runtime.getRuntime().availableProcessors(), cpu, java, os);
    }
}
