/* helptext.h - the paragraphs `help CMD` prints after the usage line and
 * the summary.  Their one source is the command's section of the man page:
 * in man/cmd-TOPIC.man, each ".SS NAME" section begins, after its usage
 * lines, with what help prints, and a line
 *     .\" help ends
 * parts it from what only the man page says.  man/man2help.awk turns that
 * help part into plain text and writes helptext.c (at build time, in the
 * build tree; tests/docs/check-help.sh checks the sections).
 */
#ifndef PV_HELPTEXT_H
#define PV_HELPTEXT_H

typedef struct pv_helptext {
	const char *name;  /* a command's name; NULL ends the array */
	const char *text;  /* paragraphs, each one line, joined by "\n" */
} pv_helptext;

/* One entry per command section of the man page, static storage. */
extern const pv_helptext pv_helptexts[];

#endif
