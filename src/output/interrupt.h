/* SPDX-License-Identifier: GPL-3.0-or-later */
/* What a run must undo when it is stopped before it completes, and the one true line it then prints.
 * A run registers here, as it goes, the --out folder it is building (a private temporary folder
 * beside the final one), the lock it holds on that folder, the child process it waits for (gnuplot),
 * and how far standard output has been written. A signal (SIGINT, SIGTERM, SIGHUP, SIGABRT) or an
 * allocation failure then kills and reaps the child, removes the temporary folder, releases the lock,
 * says on stderr what was and was not written, and exits (128 + signal; 2 out of memory). */
#ifndef FIV_CLI_INTERRUPT_H
#define FIV_CLI_INTERRUPT_H

#include <signal.h>
#include <sys/types.h>

/* Installs the handlers, records the calling thread as the one that handles them, ignores SIGPIPE
 * and SIGXFSZ (a closed pipe or a file size limit is then a write error with a message, not a silent
 * death), and puts /dev/null, opened the other way round, on a closed standard descriptor: a file
 * opened later cannot take its number, and writing to a closed stdout still fails (EBADF). */
void cli_guard_install(void);

/* The handled signals blocked (pending) in this thread between the two calls: for the moments when
 * the file system and what is registered here must change together. */
void cli_guard_block(sigset_t *saved);
void cli_guard_unblock(const sigset_t *saved);

/* The temporary folder being built (NULL: none) and the folder it becomes, for the message. */
void cli_guard_folder(const char *tmp, const char *final);
/* The --out folder is in place, complete: a later stop says so and removes nothing. */
void cli_guard_folder_done(void);
/* The lock file held (fd open on it; NULL: none). It is unlinked, then closed, when released. */
void cli_guard_lock(const char *path, int fd);
/* A file of records kept when the run stops (a sweep's checkpoint, a header line then one record a line;
 * NULL: none): a stop counts its complete records and says so ("PATH holds N samples, kept for
 * --resume"), and the folder it is in is not said to be unchanged. */
void cli_guard_kept(const char *path);
/* The child waited for (0: none). */
void cli_guard_child(pid_t pid);

enum { CLI_STDOUT_NONE, CLI_STDOUT_WRITING, CLI_STDOUT_WRITTEN };
void cli_guard_stdout(int state);

/* Ends the run now: kills and reaps the child, removes the temporary folder, releases the lock, writes
 * "fiv: WHAT; " and what was written to stderr, and exits with status. Async-signal-safe. */
_Noreturn void cli_guard_fail(const char *what, int status);

/* Undoes what is still registered (an uncommitted temporary folder, a lock, a child): the safety net
 * at the end of main, so that no error path of a command can leave them. An exit() before it (a
 * library's) ends the run through cli_guard_fail, with status 2. */
void cli_guard_cleanup(void);

/* Removes the folder path and everything in it (at most 8 levels deep), with async-signal-safe calls
 * only. Returns 0, or -1 with errno set. */
int cli_remove_tree(const char *path);

#endif
