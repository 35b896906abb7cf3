/* SIGINT and SIGTERM stop fiv at once with one line: output is held in memory or written to temporary
 * names until a command completes, so nothing partial is left under a final name. */
#include <signal.h>
#include <string.h>
#include <unistd.h>

#include "cli.h"

static void on_signal(int sig)
{
    static const char msg[] = "fiv: interrupted; no output was written\n";
    ssize_t w = write(STDERR_FILENO, msg, sizeof msg - 1);
    (void)w;
    _exit(128 + sig);
}

void cli_handle_interrupts(void)
{
    struct sigaction sa;
    memset(&sa, 0, sizeof sa);
    sa.sa_handler = on_signal;
    sigemptyset(&sa.sa_mask);
    sigaction(SIGINT, &sa, NULL);
    sigaction(SIGTERM, &sa, NULL);
}
