/* outfile.c - see outfile.h. */
#include <errno.h>
#include <fcntl.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <unistd.h>
#include "outfile.h"

int outfile_open(outfile *o, const char *path, char *err, size_t errlen)
{
    const char *slash;
    int fd;
    memset(o, 0, sizeof *o);
    if (strcmp(path, "-") == 0) {
        o->f = stdout;
        o->is_stdout = 1;
        return 0;
    }
    if (strlen(path) + 16 > sizeof o->tmp) { snprintf(err, errlen, "%s: path too long", path); return -1; }
    snprintf(o->path, sizeof o->path, "%s", path);
    slash = strrchr(path, '/');
    if (slash)
        snprintf(o->tmp, sizeof o->tmp, "%.*s.%s.XXXXXX", (int)(slash - path + 1), path, slash + 1);
    else
        snprintf(o->tmp, sizeof o->tmp, ".%s.XXXXXX", path);
    fd = mkstemp(o->tmp);
    if (fd < 0) { snprintf(err, errlen, "%s: cannot create: %s", path, strerror(errno)); o->tmp[0] = '\0'; return -1; }
    fchmod(fd, 0644);
    o->f = fdopen(fd, "wb");
    if (!o->f) {
        snprintf(err, errlen, "%s: %s", path, strerror(errno));
        close(fd);
        unlink(o->tmp);
        o->tmp[0] = '\0';
        return -1;
    }
    return 0;
}

int outfile_commit(outfile *o, char *err, size_t errlen)
{
    int bad;
    if (!o->f) return -1;
    if (o->is_stdout) {
        bad = fflush(stdout) != 0;
        o->f = NULL;
        if (bad) snprintf(err, errlen, "stdout: %s", strerror(errno));
        return bad ? -1 : 0;
    }
    bad = fflush(o->f) != 0 || ferror(o->f) || fsync(fileno(o->f)) != 0;
    if (fclose(o->f) != 0) bad = 1;
    o->f = NULL;
    if (bad) {
        snprintf(err, errlen, "%s: cannot write: %s", o->path, strerror(errno ? errno : EIO));
        unlink(o->tmp);
        return -1;
    }
    if (rename(o->tmp, o->path) != 0) {
        snprintf(err, errlen, "%s: cannot rename into place: %s", o->path, strerror(errno));
        unlink(o->tmp);
        return -1;
    }
    return 0;
}

void outfile_abort(outfile *o)
{
    if (o->f && !o->is_stdout) fclose(o->f);
    if (!o->is_stdout && o->tmp[0]) unlink(o->tmp);
    o->f = NULL;
}
