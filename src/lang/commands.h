/* commands.h - THE command table: one entry per command, the single source
 * for dispatch, argument checks, `help`, completion, `--list-commands` and
 * the man-page check (tests/docs/check-commands.sh).
 *
 * Commands are grouped by topic; each topic file (cmd_data.c, ...) defines
 * one static-storage array ending in an entry whose name is NULL, and
 * commands.c lists the groups.  Only full command names are accepted, so a
 * new command can never break a saved script by making a prefix ambiguous.
 */
#ifndef PV_COMMANDS_H
#define PV_COMMANDS_H

#include "lang/keywords.h"
#include "base/object.h"
#include "lang/parse.h"

typedef struct pv_ctx pv_ctx;

/* A key a command accepts, and its allowed words (NULL: any value). */
typedef struct pv_keyspec {
	const char *name;
	const pv_keyword *choices;
} pv_keyspec;

/* Flags: preconditions checked by the interpreter, not by handlers. */
enum {
	PV_CMD_MAKES = 1u << 0,   /* makes an object, stored as NAME or ans */
	PV_CMD_ANYKEY = 1u << 1,  /* keys are checked by the handler */
	PV_CMD_TWOTRACK = 1u << 2 /* argument 1, a profile, must have two tracks */
};

/* A handler parses its arguments, calls the core, writes any text with
 * pv_out() and, for PV_CMD_MAKES commands, returns the new object in *made
 * (with its description set).  On failure it returns the status with e set
 * and must leave the workspace untouched; any *made is freed by the caller. */
typedef pv_status (*pv_handler)(pv_ctx *c, const pv_stmt *s, pv_obj **made,
				pv_err *e);

typedef struct pv_cmd {
	const char *name;        /* full name; NULL ends a group */
	pv_handler run;
	int min_args, max_args;  /* positional arguments; max -1: no limit */
	/* kinds of positional arguments, one letter each, the last repeats:
	 * p profile, s spectrum, f function, v vehicle, r response,
	 * t table, g signal, q profile or signal, o any object, w a word
	 * (file name, text) */
	const char *argkinds;
	const pv_keyspec *keys;  /* allowed keys ending in {NULL}; or NULL */
	unsigned flags;          /* PV_CMD_* */
	const char *usage;       /* "stats P" -- identical in man/pave.1 */
	const char *summary;     /* one line for `help` */
	const char *help;        /* paragraphs for `help COMMAND` */
} pv_cmd;

typedef struct pv_cmdgroup {
	const char *title;       /* "Data and workspace" */
	const pv_cmd *cmds;
} pv_cmdgroup;

/* The groups, ending in {NULL, NULL}. */
extern const pv_cmdgroup pv_cmd_groups[];

const pv_cmd *pv_cmd_find(const char *name);
/* The closest command name to a misspelt one, or NULL (for "did you mean"). */
const char *pv_cmd_suggest(const char *name);

/* Text of `help` and `help NAME` (NAME a command or a key topic). */
void pv_help_all(pv_buf *b);
pv_status pv_help_cmd(const char *name, pv_buf *b, pv_err *e);

#endif
