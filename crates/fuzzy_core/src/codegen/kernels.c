/* The general engine's formulas (fuzzy_core/src/engine/kernels.rs) in C99 over <math.h>:
 * fuzzylite 8's membership functions, hedges, T-norms, S-norms and weighted
 * defuzzifiers, same operations in the same order. */

static inline double nmin(double a, double b) { return (isnan(a) || isnan(b)) ? NAN : (a < b ? a : b); }
static inline double nmax(double a, double b) { return (isnan(a) || isnan(b)) ? NAN : (a > b ? a : b); }
static inline double clip(double x, double lo, double hi) { double y = x < lo ? lo : x; return y > hi ? hi : y; }
static inline double scaled(double x, double h, double y) { return isnan(x) ? NAN : h * y; }

static inline double triangle(double x, double a, double b, double c, double h) {
    double rise = (x - a) / (b - a), fall = (c - x) / (c - b);
    double y = x < b ? rise : fall;
    if (x == b || (a == -INFINITY && x < b) || (c == INFINITY && x > b)) y = 1.0;
    if (x < a || x > c) y = 0.0;
    return h * y;
}
static inline double trapezoid(double x, double a, double b, double c, double d, double h) {
    double rise = (x - a) / (b - a), fall = (d - x) / (d - c);
    double y = x < b ? rise : fall;
    if ((b <= x && x <= c) || (a == -INFINITY && x < b) || (d == INFINITY && x > c)) y = 1.0;
    if (x < a || x > d) y = 0.0;
    return h * y;
}
static inline double rectangle(double x, double start, double end, double h) {
    double s = start < end ? start : end;
    double e = start > end ? start : end;
    return scaled(x, h, (s <= x && x <= e) ? 1.0 : 0.0);
}
static inline double ramp(double x, double s, double e, double h) {
    int increasing = s < e, decreasing = s > e;
    double y;
    if (isnan(x) || increasing == decreasing) return NAN;
    if (increasing && e > x && x > s) y = (x - s) / (e - s);
    else if (decreasing && e < x && x < s) y = (s - x) / (s - e);
    else if ((increasing && x >= e) || (decreasing && x <= e)) y = 1.0;
    else y = 0.0;
    return h * y;
}
static inline double gaussian(double x, double mean, double sd, double h) {
    double d = x - mean;
    return scaled(x, h, exp(-(d * d) / (2.0 * (sd * sd))));
}
static inline double gaussian_product(double x, double ma, double sa, double mb, double sb, double h) {
    double a, b;
    if (isnan(x)) return NAN;
    a = x < ma ? gaussian(x, ma, sa, 1.0) : 1.0;
    b = x > mb ? gaussian(x, mb, sb, 1.0) : 1.0;
    return h * a * b;
}
static inline double bell(double x, double center, double width, double slope, double h) {
    return scaled(x, h, 1.0 / (1.0 + pow(fabs((x - center) / width), 2.0 * slope)));
}
static inline double sigmoid(double x, double inflection, double slope, double h) {
    if (isnan(x)) return NAN;
    return h / (1.0 + exp(-slope * (x - inflection)));
}
static inline double sigmoid_difference(double x, double left, double rising, double falling, double right, double h) {
    double a = sigmoid(x, left, rising, 1.0), b = sigmoid(x, right, falling, 1.0);
    return scaled(x, h, fabs(a - b));
}
static inline double sigmoid_product(double x, double left, double rising, double falling, double right, double h) {
    double a = sigmoid(x, left, rising, 1.0), b = sigmoid(x, right, falling, 1.0);
    return scaled(x, h, a * b);
}
static inline double s_curve(double x, double s, double e) {
    double t;
    if (x <= s) return 0.0;
    if (x <= 0.5 * (s + e)) { t = (x - s) / (e - s); return 2.0 * (t * t); }
    if (x < e) { t = (x - e) / (e - s); return 1.0 - 2.0 * (t * t); }
    return 1.0;
}
static inline double z_curve(double x, double s, double e) {
    double t;
    if (x <= s) return 1.0;
    if (x < 0.5 * (s + e)) { t = (x - s) / (e - s); return 1.0 - 2.0 * (t * t); }
    if (x < e) { t = (x - e) / (e - s); return 2.0 * (t * t); }
    return 0.0;
}
static inline double s_shape(double x, double start, double end, double h) { return scaled(x, h, s_curve(x, start, end)); }
static inline double z_shape(double x, double start, double end, double h) { return scaled(x, h, z_curve(x, start, end)); }
static inline double pi_shape(double x, double bl, double tl, double tr, double br, double h) {
    if (isnan(x)) return NAN;
    return h * s_curve(x, bl, tl) * z_curve(x, tr, br);
}
static inline double cosine(double x, double center, double width, double h) {
    int within = x >= center - 0.5 * width && x <= center + 0.5 * width;
    double y = (isfinite(x) && within)
        ? 0.5 * (1.0 + cos(2.0 / width * 3.14159265358979311600 * (x - center))) : 0.0;
    return scaled(x, h, y);
}
static inline double spike(double x, double center, double width, double h) {
    return scaled(x, h, exp(-fabs(10.0 / width * (x - center))));
}
static inline double concave(double x, double i, double e, double h) {
    double y;
    if (i <= e && x < e) y = (e - i) / (2.0 * e - i - x);
    else if (i >= e && x > e) y = (i - e) / (i - 2.0 * e + x);
    else y = 1.0;
    return scaled(x, h, y);
}
static inline double binary(double x, double start, double direction, double h) {
    int right = direction > start && x >= start, left = direction < start && x <= start;
    return scaled(x, h, (right || left) ? 1.0 : 0.0);
}

static inline double very(double x) { return x * x; }
static inline double somewhat(double x) { return sqrt(x); }
static inline double extremely(double x) { double t = 1.0 - x; return x <= 0.5 ? 2.0 * (x * x) : 1.0 - 2.0 * (t * t); }
static inline double seldom(double x) { return x <= 0.5 ? sqrt(0.5 * x) : 1.0 - sqrt(0.5 * (1.0 - x)); }
static inline double not(double x) { return 1.0 - x; }

static inline double minimum(double a, double b) { return nmin(a, b); }
static inline double algebraic_product(double a, double b) { return a * b; }
static inline double bounded_difference(double a, double b) { return nmax(0.0, a + b - 1.0); }
static inline double drastic_product(double a, double b) { return nmax(a, b) == 1.0 ? nmin(a, b) : 0.0; }
static inline double einstein_product(double a, double b) { return (a * b) / (2.0 - (a + b - a * b)); }
static inline double hamacher_product(double a, double b) { return a + b != 0.0 ? (a * b) / (a + b - a * b) : 0.0; }
static inline double nilpotent_minimum(double a, double b) { return a + b > 1.0 ? nmin(a, b) : 0.0; }

static inline double maximum(double a, double b) { return nmax(a, b); }
static inline double algebraic_sum(double a, double b) { return a + b - (a * b); }
static inline double bounded_sum(double a, double b) { return nmin(1.0, a + b); }
static inline double drastic_sum(double a, double b) { return nmin(a, b) == 0.0 ? nmax(a, b) : 1.0; }
static inline double einstein_sum(double a, double b) { return (a + b) / (1.0 + a * b); }
static inline double hamacher_sum(double a, double b) { return a * b != 1.0 ? (a + b - 2.0 * a * b) / (1.0 - a * b) : 1.0; }
static inline double nilpotent_maximum(double a, double b) { return a + b < 1.0 ? nmax(a, b) : 1.0; }
static inline double normalized_sum(double a, double b) { return (a + b) / nmax(1.0, a + b); }
static inline double unbounded_sum(double a, double b) { return a + b; }

static inline double activation(double w) { return (isnan(w) || w == -INFINITY) ? 0.0 : (w == INFINITY ? 1.0 : w); }
static inline double weighted_average(double ws, double sw) { return ws / sw; }
static inline double weighted_sum(double ws, double sw) { return (ws / sw) * sw; }
