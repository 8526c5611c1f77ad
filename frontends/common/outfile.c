/* outfile.c - see outfile.h. */
#define _XOPEN_SOURCE 700 /* realpath */
#include <errno.h>
#include <fcntl.h>
#include <limits.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <time.h>
#include <unistd.h>
#include "outfile.h"

volatile const char *outfile_pending[4];

static void remember(const char *tmp, int on)
{
    int i;
    for (i = 0; i < 4; i++) {
        if (on && !outfile_pending[i]) { outfile_pending[i] = tmp; return; }
        if (!on && outfile_pending[i] == tmp) { outfile_pending[i] = NULL; return; }
    }
}

/* The directory part of path ("." if none) into dir. */
static void dir_of(const char *path, char *dir, size_t n)
{
    const char *slash = strrchr(path, '/');
    if (!slash) snprintf(dir, n, ".");
    else if (slash == path) snprintf(dir, n, "/");
    else snprintf(dir, n, "%.*s", (int)(slash - path), path);
}

/* Follow a symlink to the file it names; path stays as given otherwise. */
static int resolve(const char *path, char *out, size_t n, char *err, size_t errlen)
{
    struct stat ls;
    if (lstat(path, &ls) == 0 && S_ISLNK(ls.st_mode)) {
        char real[PATH_MAX];
        if (!realpath(path, real)) {
            snprintf(err, errlen, "%s: a symlink to nothing (%s)", path, strerror(errno));
            return -1;
        }
        snprintf(out, n, "%s", real);
        return 0;
    }
    if (strlen(path) >= n) { snprintf(err, errlen, "%s: path too long", path); return -1; }
    snprintf(out, n, "%s", path);
    return 0;
}

int outfile_check(const char *path, char *err, size_t errlen)
{
    char p[4096], dir[4096];
    struct stat st;
    size_t len = strlen(path);
    if (strcmp(path, "-") == 0) return 0;
    if (len == 0) { snprintf(err, errlen, "an empty output file name"); return -1; }
    if (path[len - 1] == '/') { snprintf(err, errlen, "%s: names a directory, not a file", path); return -1; }
    if (resolve(path, p, sizeof p, err, errlen) != 0) return -1;
    if (stat(p, &st) == 0) {
        if (S_ISDIR(st.st_mode)) { snprintf(err, errlen, "%s: is a directory", path); return -1; }
        if (!S_ISREG(st.st_mode)) return access(p, W_OK) == 0 ? 0 : (snprintf(err, errlen, "%s: %s", path, strerror(errno)), -1);
    }
    dir_of(p, dir, sizeof dir);
    if (stat(dir, &st) != 0) { snprintf(err, errlen, "%s: cannot create: %s", path, strerror(errno)); return -1; }
    if (!S_ISDIR(st.st_mode)) { snprintf(err, errlen, "%s: cannot create: %s is not a directory", path, dir); return -1; }
    if (access(dir, W_OK | X_OK) != 0) { snprintf(err, errlen, "%s: cannot create: %s", path, strerror(errno)); return -1; }
    return 0;
}

int outfile_same(const char *a, const char *b)
{
    struct stat sa, sb;
    char da[4096], db[4096], ra[PATH_MAX], rb[PATH_MAX];
    const char *na, *nb;
    if (strcmp(a, "-") == 0 || strcmp(b, "-") == 0) return 0;
    if (stat(a, &sa) == 0 && stat(b, &sb) == 0) return sa.st_dev == sb.st_dev && sa.st_ino == sb.st_ino;
    dir_of(a, da, sizeof da);
    dir_of(b, db, sizeof db);
    if (!realpath(da, ra) || !realpath(db, rb)) return 0;
    na = strrchr(a, '/') ? strrchr(a, '/') + 1 : a;
    nb = strrchr(b, '/') ? strrchr(b, '/') + 1 : b;
    return strcmp(ra, rb) == 0 && strcmp(na, nb) == 0;
}

/* Open the file itself for writing (devices, FIFOs). Non-blocking: a FIFO's reader gets
 * three seconds to turn up, then it is an error, not a hang that no signal could end. */
static int open_in_place(outfile *o, const char *shown, char *err, size_t errlen)
{
    int fd = -1, flags, tries;
    for (tries = 0; tries < 60; tries++) {
        struct timespec pause = {0, 50000000L};
        fd = open(o->path, O_WRONLY | O_NOCTTY | O_NONBLOCK);
        if (fd >= 0 || errno != ENXIO) break;
        nanosleep(&pause, NULL);
    }
    if (fd < 0 && errno == ENXIO) {
        snprintf(err, errlen, "%s: a FIFO that nobody is reading (waited 3 s)", shown);
        return -1;
    }
    if (fd >= 0 && (flags = fcntl(fd, F_GETFL)) >= 0) fcntl(fd, F_SETFL, flags & ~O_NONBLOCK);
    if (fd < 0 || !(o->f = fdopen(fd, "wb"))) {
        snprintf(err, errlen, "%s: cannot write: %s", shown, strerror(errno));
        if (fd >= 0) close(fd);
        return -1;
    }
    o->in_place = 1;
    return 0;
}

/* Create the temporary beside the file, with the mode the result should have. */
static int open_beside(outfile *o, const char *shown, char *err, size_t errlen)
{
    char dir[sizeof o->tmp - 32]; /* room for the temporary's name after it */
    int fd;
    dir_of(o->path, dir, sizeof dir);
    if (strlen(dir) + 20 > sizeof o->tmp) { snprintf(err, errlen, "%s: path too long", shown); return -1; }
    snprintf(o->tmp, sizeof o->tmp, "%s/.coaster-XXXXXX", dir);
    fd = mkstemp(o->tmp);
    if (fd < 0) { snprintf(err, errlen, "%s: cannot create: %s", shown, strerror(errno)); o->tmp[0] = '\0'; return -1; }
    remember(o->tmp, 1);
    if (fchmod(fd, o->mode) != 0 || !(o->f = fdopen(fd, "wb"))) {
        snprintf(err, errlen, "%s: %s", shown, strerror(errno));
        close(fd);
        outfile_abort(o);
        return -1;
    }
    return 0;
}

int outfile_open(outfile *o, const char *path, char *err, size_t errlen)
{
    struct stat st;
    mode_t mask;
    memset(o, 0, sizeof *o);
    if (strcmp(path, "-") == 0) {
        o->f = stdout;
        o->is_stdout = 1;
        return 0;
    }
    if (outfile_check(path, err, errlen) != 0 || resolve(path, o->path, sizeof o->path, err, errlen) != 0) return -1;
    mask = umask(0);
    umask(mask);
    o->mode = 0666 & ~mask;
    if (stat(o->path, &st) == 0) {
        if (!S_ISREG(st.st_mode)) return open_in_place(o, path, err, errlen);
        o->mode = st.st_mode & 07777;
        o->copy_back = st.st_nlink > 1;
    }
    return open_beside(o, path, err, errlen);
}

/* Copy the finished temporary into the (hard-linked) file: the space is reserved first, so a
 * full disk fails before the old content is touched. */
static int copy_into(const char *from, const char *to)
{
    char buf[65536];
    ssize_t n;
    struct stat st;
    int in = open(from, O_RDONLY), out = in < 0 ? -1 : open(to, O_WRONLY), bad = in < 0 || out < 0;
    if (!bad && (fstat(in, &st) != 0 || (st.st_size > 0 && (errno = posix_fallocate(out, 0, st.st_size)) != 0)))
        bad = 1;
    if (!bad && ftruncate(out, st.st_size) != 0) bad = 1;
    while (!bad && (n = read(in, buf, sizeof buf)) != 0) {
        ssize_t done = 0;
        if (n < 0) { bad = errno != EINTR; continue; }
        while (!bad && done < n) {
            ssize_t w = write(out, buf + done, (size_t)(n - done));
            if (w < 0) bad = errno != EINTR;
            else done += w;
        }
    }
    if (out >= 0 && (fsync(out) != 0 || close(out) != 0)) bad = 1;
    if (in >= 0) close(in);
    return bad ? -1 : 0;
}

int outfile_commit(outfile *o, char *err, size_t errlen)
{
    int bad;
    if (!o->f) return -1;
    errno = 0;
    bad = fflush(o->f) != 0 || ferror(o->f);
    if (o->is_stdout) {
        o->f = NULL;
        if (bad) snprintf(err, errlen, "stdout: cannot write: %s", strerror(errno ? errno : EIO));
        return bad ? -1 : 0;
    }
    if (!bad && !o->in_place && fsync(fileno(o->f)) != 0) bad = 1;
    if (fclose(o->f) != 0) bad = 1;
    o->f = NULL;
    if (!bad && !o->in_place && o->copy_back && copy_into(o->tmp, o->path) != 0) {
        /* the old content may be gone now: keep the complete new one, and say where */
        snprintf(err, errlen, "%s: cannot write: %s (the whole output is in %s)", o->path, strerror(errno ? errno : EIO), o->tmp);
        remember(o->tmp, 0);
        o->tmp[0] = '\0';
        return -1;
    }
    if (!bad && !o->in_place && !o->copy_back && rename(o->tmp, o->path) != 0) bad = 1;
    if (bad) snprintf(err, errlen, "%s: cannot write: %s", o->path, strerror(errno ? errno : EIO));
    if (o->tmp[0] && (bad || o->copy_back)) unlink(o->tmp);
    remember(o->tmp, 0);
    o->tmp[0] = '\0';
    return bad ? -1 : 0;
}

void outfile_abort(outfile *o)
{
    if (o->f && !o->is_stdout) fclose(o->f);
    if (o->tmp[0]) unlink(o->tmp);
    remember(o->tmp, 0);
    o->tmp[0] = '\0';
    o->f = NULL;
}
