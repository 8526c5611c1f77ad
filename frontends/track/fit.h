/* fit.h - cubic Bezier pieces fitted to a closed run of points that carry their unit tangents
 * (an NL2 CSV's rows), in double: each piece's end tangents are the rows' own, so every joint is
 * tangent-continuous by construction; its two handle lengths are solved by least squares on
 * Newton-refined parameters (Schneider, "An algorithm for automatically fitting digitized
 * curves", Graphics Gems 1990), and the loop is cut greedily into the longest pieces that fit. */
#ifndef COASTER_FIT_H
#define COASTER_FIT_H

/* The rows: p[i], t[i] (unit) for i = 0..n, where row n is row 0 again (the loop closed). */
typedef struct fit_rows {
    const double (*p)[3], (*t)[3];
    int n;
    double tol;       /* metres: a row's largest distance from its piece */
} fit_rows;

/* One piece from row a to row b (0 <= a < b <= n): control points cp, the rows' parameters in
 * u[a..b]; returns the largest distance of rows a..b from it. */
double fit_piece(const fit_rows *r, int a, int b, double cp[4][3], double *u);
/* Cut the loop from row 0 into pieces: the first row of each in start[] (at most cap; the count
 * is returned even when it is more, start[] then holding the first cap), u[0..n] the parameters
 * within each piece, cp[] (cap of them) the pieces. */
int fit_partition(const fit_rows *r, int cap, int *start, double (*cp)[4][3], double *u);
/* Split piece k of count at row m (start[k] < m < the next start; room for one more): both
 * halves fitted again. The new count (count itself when m is not inside the piece). */
int fit_split(const fit_rows *r, int count, int k, int m, int *start, double (*cp)[4][3], double *u);
/* Point of a cubic at u, and the parameter near u0 closest to q (Newton, clamped to [0,1]). */
void fit_eval(double cp[4][3], double u, double out[3]);
double fit_nearest(double cp[4][3], const double q[3], double u0, double *dist);
#endif
