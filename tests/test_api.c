/* tests/test_api.c - the public surface as a whole: the NULL sweep of tests/api_null.h (every
   pointer of every public function NULL in turn: SS_ERR_NULL or a documented no-op, never a
   crash), and the check that the sweep covers every public function with a pointer argument
   that stratsamp.h declares (read from the header itself, so a new function without its NULL
   check fails here). Run from the repository root (make test does). */
#define STRATSAMP_IMPLEMENTATION
#include "stratsamp.h"
#include "check.h"
#include "api_null.h"
#include <stdlib.h>
#include <string.h>

static void null_check(int ok, const char *fn, const char *what)
{
    CHECK(ok, "%s with %s", fn, what);
}
#define NULL_CHECK_(c, fn, what) null_check(!!(c), fn, what)

static int covered(const char *name)
{
    int i;
    for (i = 0; api_null_names[i]; ++i)
        if (!strcmp(api_null_names[i], name)) return 1;
    return 0;
}

/* Every declaration that starts a line with SSDEF, SS__GETDEF or SS__WARPDEF, up to its ')': the public
   functions (names with a double underscore are private), those with a pointer or array
   parameter must be in the sweep. */
static void check_coverage(void)
{
    FILE *f = fopen("stratsamp.h", "rb");
    static char text[1u << 20];
    size_t len;
    char *p;
    int decls = 0, withptr = 0;
    CHECK(f != NULL, "stratsamp.h opens (run from the repository root)");
    if (!f) return;
    len = fread(text, 1, sizeof text - 1u, f);
    fclose(f);
    text[len] = 0;
    CHECK(len < sizeof text - 1u, "stratsamp.h read whole (%lu bytes)", (unsigned long)len);
    for (p = text; (p = strstr(p, "\n")) != NULL; ++p) {
        char *d = p + 1, *open, *close, *name;
        char nm[96];
        size_t nl;
        if (strncmp(d, "SSDEF ", 6) && strncmp(d, "SS__GETDEF ", 11) && strncmp(d, "SS__WARPDEF ", 12)) continue;
        open = strchr(d, '(');
        close = open ? strchr(open, ')') : NULL;
        if (!open || !close || memchr(d, ';', (size_t)(open - d)) || memchr(d, '{', (size_t)(open - d))) continue;
        for (name = open; name > d && (name[-1] == '_' || (name[-1] >= 'a' && name[-1] <= 'z') ||
                                       (name[-1] >= '0' && name[-1] <= '9')); --name) {}
        nl = (size_t)(open - name);
        if (nl == 0 || nl >= sizeof nm) continue;
        memcpy(nm, name, nl);
        nm[nl] = 0;
        if (strncmp(nm, "ss_", 3) || strstr(nm, "__")) continue;
        ++decls;
        if (memchr(open, '*', (size_t)(close - open)) || memchr(open, '[', (size_t)(close - open))) {
            ++withptr;
            CHECK(covered(nm), "%s takes a pointer: tests/api_null.h must call it with each pointer NULL", nm);
        }
    }
    CHECK(decls >= 80 && withptr >= 60, "the header's public functions found (%d, %d with pointers)", decls, withptr);
}

int main(void)
{
    API_NULL_SWEEP(NULL_CHECK_);
    check_coverage();
    return check_done("api");
}
