/* tests/check.h - the tiny check helper every C test shares.
   CHECK(cond, fmt, ...) counts a pass or prints the failure; check_done() prints the line
   "#result P F" that tests/run.sh adds up, and returns the exit status. */
#ifndef SS_CHECK_H
#define SS_CHECK_H
#include <stdio.h>
#include <stdarg.h>

static int check__pass, check__fail;

static void check__report(int ok, const char *file, int line, const char *fmt, ...)
{
    va_list ap;
    if (ok) { ++check__pass; return; }
    ++check__fail;
    printf("FAIL %s:%d: ", file, line);
    va_start(ap, fmt);
    vprintf(fmt, ap);
    va_end(ap);
    printf("\n");
    fflush(stdout);
}

/* CHECK(cond, "format", args...): one assertion. A message is required so that a failure
   says what was expected. */
#define CHECK(cond, ...) check__report(!!(cond), __FILE__, __LINE__, __VA_ARGS__)

static int check_done(const char *name)
{
    printf("[%s] %d ok, %d failing\n", name, check__pass, check__fail);
    printf("#result %d %d\n", check__pass, check__fail);
    return check__fail ? 1 : 0;
}
#endif
