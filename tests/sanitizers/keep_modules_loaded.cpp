// Linked into the GL test binary and the specula executable in sanitizer builds only
// (SPECULA_SANITIZE; scripts/sanitize.sh). Makes dlclose() keep every module mapped.
//
// Why: Mesa (through libglvnd) dlclose()s a driver module at exit while memory it allocated is
// still referenced only from that module's globals (two 56-byte callocs per process that draws
// anything). Once the module is unmapped, LeakSanitizer's exit-time scan no longer sees those
// globals and reports the blocks as leaked from an "<unknown module>", a stack no suppression can
// name. With the module kept mapped the blocks are reachable and nothing is reported, so the GL
// tests run with leak checking on and no suppression at all. Specula itself never unloads a
// library; keeping modules mapped until the process exits changes nothing else.
//
// The definition interposes libc's because the executable exports it (-Wl,--export-dynamic-symbol
// in the CMake files) and comes first in the global symbol lookup order.
extern "C" __attribute__((visibility("default"))) int dlclose(void* /*handle*/) { return 0; }
