# Builds the exported controller and its replay in C99 with GCC or Clang (their vector
# extensions) and libm.
# -ffp-contract=off keeps every operation rounded as written (no fused multiply-adds) and
# -fno-tree-slp-vectorize stops GCC from forming fused add-subtracts all the same: the study's code
# was compiled so, and the results are then the study's, bit for bit (README.md). Never -ffast-math.
CC ?= cc
# the target's instruction set, e.g. ARCH=-march=native when building on the target itself
ARCH ?=
CFLAGS ?= -std=c99 -O3 $(ARCH) -ffp-contract=off -fno-tree-slp-vectorize -fno-math-errno -fno-trapping-math \
  -Wall -pedantic

replay: replay.c mpct_controller.c mpct_controller.h
	$(CC) $(CFLAGS) -o $@ replay.c mpct_controller.c -lm

mpct_controller.o: mpct_controller.c mpct_controller.h
	$(CC) $(CFLAGS) -c mpct_controller.c

clean:
	rm -f replay mpct_controller.o
