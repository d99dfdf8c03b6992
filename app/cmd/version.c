/*
 * capsule version (and capsule --version): print the version the build recorded in
 * build/version.h (scripts/version.sh: git describe, else the VERSION file).
 */
#include "cli.h"
#include "commands.h"
#include "version.h"

const char *version_string(void)
{
    return CAPSULE_VERSION;
}

const char *version_date(void)
{
    return CAPSULE_DATE;
}

static const opt_group version_groups[] = {{0}};

const cmd_entry cmd_version_entry = {
    .name = "version",
    .summary = "print the version (also capsule --version)",
    .usage = "version",
    .about = "Print the version of capsule: the git description of the source it was built\n"
             "from, or the release in its VERSION file.",
    .groups = version_groups,
    .exec = cmd_version,
};

int cmd_version(int argc, char **argv)
{
    int rc = opt_parse(&cmd_version_entry, argc, argv, NULL, NULL);
    if (rc != OPT_GO)
        return rc;
    printf("capsule %s\n", version_string());
    return EXIT_OK;
}
