/*
 * Linked into the sanitizer build only (make asan; the Makefile adds it when SAN is set), never
 * into the product: LeakSanitizer calls this hook if it exists. fontconfig keeps its
 * configuration for the life of the process once Cairo has looked up a font, which LSan
 * reports as a leak. scripts/lsan.supp says the same through LSAN_OPTIONS; the hook covers runs
 * that do not see that variable, like the explorer the e2e test starts under `env -i`.
 */
const char *__lsan_default_suppressions(void);
const char *__lsan_default_suppressions(void)
{
    return "leak:libfontconfig.so\n";
}
