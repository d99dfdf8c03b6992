/* capsule report: placeholder until the report lands (see capsule figure). */
#include "cli.h"
#include "commands.h"

int cmd_report(int argc, char **argv)
{
    (void)argc;
    (void)argv;
    cli_error("report: not available yet in this build; use capsule figure");
    return EXIT_FAIL;
}
