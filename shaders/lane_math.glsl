// Integer index arithmetic for the adaptive kernels without / and %:
// llvmpipe has no SIMD integer divide, so each of those runs one lane at a
// time (a CPU divide per lane), and it runs every branch of a kernel, taken
// or not, so the wraps are selects. The index kernel spent most of its time
// in them (a 64 x 64 net: 2.1 of 4 ms a camera move).
#ifndef LANE_MATH_GLSL
#define LANE_MATH_GLSL

// (a / b, a % b) for 0 <= a < 2^24 and b > 0: the float quotient's integer
// part is within one of a / b (both convert exactly; any division rounds
// by less than one unit there), and the two selects correct it.
ivec2 divMod(int a, int b) {
    int q = int(float(a) / float(b));
    q -= q * b > a ? 1 : 0;
    q += (q + 1) * b <= a ? 1 : 0;
    return ivec2(q, a - q * b);
}

// i mod n for -n <= i < 2n (a net index one period off at most: nets have
// at least 4 rows and columns, and the kernels reach 3 past the last).
int wrapOnce(int i, int n) {
    i += i < 0 ? n : 0;
    return i >= n ? i - n : i;
}

#endif
