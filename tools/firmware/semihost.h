/* semihost.h - ARM semihosting (bkpt 0xab in Thumb): QEMU's -semihosting prints and exits. */
#ifndef COASTER_SEMIHOST_H
#define COASTER_SEMIHOST_H
static inline int semihost(int op, const void *arg)
{
    register int r0 __asm__("r0") = op;
    register const void *r1 __asm__("r1") = arg;
    __asm__ volatile("bkpt 0xab" : "+r"(r0) : "r"(r1) : "memory");
    return r0;
}
#define SEMIHOST_WRITE0 0x04
#define SEMIHOST_EXIT 0x18
#define SEMIHOST_EXIT_OK 0x20026    /* ADP_Stopped_ApplicationExit: QEMU exits 0 */
#define SEMIHOST_EXIT_ERROR 0x20023 /* ADP_Stopped_RunTimeErrorUnknown: QEMU exits 1 */
#endif
