# stratsamp - see README.md. Honours CC, CFLAGS, LDFLAGS and BUILD (default build), e.g.
#   make BUILD=out-ppc CC=powerpc-linux-gnu-gcc LDFLAGS=-static ssgen
#   make CC=tcc ssgen
BUILD   ?= build
CFLAGS  ?= -O2
LDFLAGS ?=
PYTHON  ?= /usr/bin/python3
STD     := -std=c99
WARN    := -Wall -Wextra -pedantic -Werror
CPPFLAGS_ALL := -I. -isystem /usr/include/stb
LDLIBS  := -lm

HDR := stratsamp.h
# .exe when $(CC) targets Windows (mingw-w64, clang for *-windows-*, Cygwin): the targets
# then name the files the linker writes, so a second make does not relink
MACHINE := $(shell $(CC) -dumpmachine 2>/dev/null)
EXE ?= $(if $(findstring mingw,$(MACHINE))$(findstring windows,$(MACHINE))$(findstring cygwin,$(MACHINE)),.exe)
GLHDR := stratsamp_gl.h

# A probe: 1 when $(CC) $(LDFLAGS) builds the C program $(1) with the libraries $(2) and says
# nothing (so a static link, where dlopen cannot work, counts as a failure). It links to a
# temporary file: some linkers, tcc's among them, replace an existing output file, and as root
# that would replace /dev/null.
ss_probe = $(shell t=$$(mktemp); printf '$(1)' | $(CC) $(LDFLAGS) -x c - -o $$t $(2) >$$t.e 2>&1 && ! [ -s $$t.e ] && echo 1 || echo 0; rm -f $$t $$t.e)
PROBE_DL := \043include <dlfcn.h>\nint main(void) { return dlopen("", RTLD_NOW) == 0; }\n
PROBE_OSMESA := \043include <GL/osmesa.h>\nint main(void) { return OSMesaGetCurrentContext() != 0; }\n
PROBE_EGL := \043include <EGL/egl.h>\nint main(void) { return eglGetError() == 0; }\n
PROBE_STB := \043define STB_IMAGE_WRITE_IMPLEMENTATION\n\043include <stb_image_write.h>\nint main(void) { unsigned char p[3] = {0}; return stbi_write_png("", 1, 1, 3, p, 3); }\n
PROBE_SO := int ss_probe_so(void);\nint ss_probe_so(void) { return 1; }\n

# GPU path of ssgen (--gl): GL=1 builds it in, GL=0 leaves it out (ssgen --gl then exits 2 with
# a message). It loads libOSMesa, else libEGL, with dlopen only when --gl is given, so the
# build needs no GL header or library, and ssgen without --gl maps none. auto: on when $(CC)
# links a dlopen call cleanly (not on Windows, not with -static), so cross and tcc builds work
# unchanged.
GL ?= auto
ifeq ($(wildcard stratsamp_gl.h),)
GL := 0
endif
ifeq ($(GL),auto)
GL := $(call ss_probe,$(PROBE_DL),-ldl)
endif
ifeq ($(GL),1)
GL_DEFS := -DSSGEN_WITH_GL
GL_LIBS := -ldl
endif
# ssgen --png (pictures of points, spectra and error curves) needs stb_image_write.h (libstb-dev,
# found under /usr/include/stb): PNG=1 builds it in, PNG=0 leaves it out (ssgen --png then
# exits 2 with a message), auto: on where $(CC) compiles and links it cleanly, so tcc, cross and
# Windows builds pick it up where the header is there and build without it where it is not.
PNG ?= auto
ifeq ($(PNG),auto)
PNG := $(call ss_probe,$(PROBE_STB),$(CPPFLAGS_ALL) -lm)
endif
ifeq ($(PNG),1)
PNG_DEFS := -DSSGEN_WITH_PNG
endif
# build/libstratsamp.so, the shared library under examples/python/stratsamp.py (ctypes): where
# $(CC) builds a shared object (not for Windows targets, not with -static); SO=0 leaves it out
SO ?= auto
ifeq ($(SO),auto)
SO := $(if $(EXE),0,$(call ss_probe,$(PROBE_SO),-fPIC -shared))
endif

# OSMesa and EGL linked the usual way (tests/test_gl.c, glbench): where headers and libraries
# are installed (libosmesa6-dev, libegl-dev)
HAVE_OSMESA := $(if $(wildcard stratsamp_gl.h),$(call ss_probe,$(PROBE_OSMESA),-lOSMesa),0)
HAVE_EGL := $(if $(wildcard stratsamp_gl.h),$(call ss_probe,$(PROBE_EGL),-lEGL),0)

TEST_SRCS := $(wildcard tests/test_*.c)
TEST_BINS := $(patsubst tests/%.c,$(BUILD)/tests/%$(EXE),$(TEST_SRCS))

.PHONY: all ssgen pathtrace bench-bin tests test bench demo stress sanitize cross-test clean glbench peers glbench-egl pylib
all: ssgen pathtrace bench-bin tests $(if $(filter 1,$(HAVE_OSMESA)),glbench) $(if $(filter 1,$(SO)),pylib)

ssgen: $(BUILD)/ssgen$(EXE)
pathtrace: $(BUILD)/pathtrace$(EXE)
bench-bin: $(BUILD)/benchmark$(EXE)
glbench: $(BUILD)/glbench$(EXE)
pylib: $(BUILD)/libstratsamp.so
tests: $(TEST_BINS)

$(BUILD) $(BUILD)/tests:
	mkdir -p $@

SSGEN_SRCS := examples/ssgen.c examples/raster.h
$(BUILD)/ssgen$(EXE): $(SSGEN_SRCS) $(HDR) $(wildcard $(GLHDR)) | $(BUILD)
	$(CC) $(STD) $(WARN) $(CPPFLAGS_ALL) $(GL_DEFS) $(PNG_DEFS) $(CFLAGS) -o $@ examples/ssgen.c $(LDFLAGS) $(GL_LIBS) $(LDLIBS)

# the library as a shared object for ctypes (examples/python/stratsamp.py)
$(BUILD)/libstratsamp.so: examples/python/libstratsamp.c $(HDR) | $(BUILD)
	$(CC) $(STD) $(WARN) $(CPPFLAGS_ALL) $(CFLAGS) -fPIC -shared -o $@ examples/python/libstratsamp.c $(LDFLAGS) $(LDLIBS)

$(BUILD)/pathtrace$(EXE): examples/pathtrace.c $(HDR) | $(BUILD)
	$(CC) $(STD) $(WARN) $(CPPFLAGS_ALL) $(CFLAGS) -o $@ examples/pathtrace.c $(LDFLAGS) $(LDLIBS)

# the bench binary is $(BUILD)/benchmark: $(BUILD)/bench is the directory it writes to
$(BUILD)/benchmark$(EXE): examples/bench.c examples/raster.h $(HDR) $(wildcard $(GLHDR)) | $(BUILD)
	$(CC) $(STD) $(WARN) $(CPPFLAGS_ALL) $(GL_DEFS) $(CFLAGS) -o $@ examples/bench.c $(LDFLAGS) $(GL_LIBS) -lgsl -lgslcblas $(LDLIBS)
# the same with the portable kernels alone, compiled for AVX2 (-mavx2: what one body compiled
# twice would give), against which make bench weighs the renderer sampler's AVX2 kernels
$(BUILD)/benchmark-portable-avx2$(EXE): examples/bench.c examples/raster.h $(HDR) | $(BUILD)
	$(CC) $(STD) $(WARN) $(CPPFLAGS_ALL) $(CFLAGS) -DSTRATSAMP_NO_SIMD -mavx2 -o $@ examples/bench.c $(LDFLAGS) -lgsl -lgslcblas $(LDLIBS)

$(BUILD)/glbench$(EXE): examples/glbench.c $(HDR) $(GLHDR) | $(BUILD)
	$(CC) $(STD) $(WARN) $(CPPFLAGS_ALL) $(CFLAGS) -o $@ examples/glbench.c $(LDFLAGS) -lOSMesa $(LDLIBS)

# the GLSL renderer sampler in a compute shader, headless on OSMesa and EGL where they link
# (tests/test_gpu_integrate.sh runs it)
GI_DEFS := $(if $(filter 1,$(HAVE_OSMESA)),-DSTRATSAMP_GL_OSMESA) $(if $(filter 1,$(HAVE_EGL)),-DSTRATSAMP_GL_EGL)
GI_LIBS := $(if $(filter 1,$(HAVE_OSMESA)),-lOSMesa) $(if $(filter 1,$(HAVE_EGL)),-lEGL)
.PHONY: gpu_integrate
gpu_integrate: $(BUILD)/gpu_integrate
all: $(if $(filter 1,$(HAVE_OSMESA) $(HAVE_EGL)),gpu_integrate)
$(BUILD)/gpu_integrate: examples/gpu_integrate.c $(HDR) $(GLHDR) | $(BUILD)
	$(CC) $(STD) $(WARN) $(CPPFLAGS_ALL) $(GI_DEFS) $(CFLAGS) -o $@ examples/gpu_integrate.c $(LDFLAGS) $(GI_LIBS) $(LDLIBS)

# a path tracer in one compute shader on the GLSL sampler against a PCG baseline, where OSMesa
# links (make demo runs it; tests/test_gpu_pathtrace.sh); its PNG where stb_image_write is there
.PHONY: gpu_pathtrace
gpu_pathtrace: $(BUILD)/gpu_pathtrace
all: $(if $(filter 1,$(HAVE_OSMESA)),gpu_pathtrace)
$(BUILD)/gpu_pathtrace: examples/gpu_pathtrace.c $(HDR) $(GLHDR) | $(BUILD)
	$(CC) $(STD) $(WARN) $(CPPFLAGS_ALL) $(GI_DEFS) $(if $(filter 1,$(PNG)),-DGPU_PATHTRACE_PNG) $(CFLAGS) -o $@ examples/gpu_pathtrace.c $(LDFLAGS) $(GI_LIBS) $(LDLIBS)

# Per-test extra definitions and libraries: DEFS_test_NAME, LIBS_test_NAME
DEFS_test_gl := $(if $(filter 1,$(HAVE_OSMESA)),,-DTEST_GL_NO_OSMESA) $(if $(filter 1,$(HAVE_EGL)),,-DTEST_GL_NO_EGL)
LIBS_test_gl := $(if $(filter 1,$(HAVE_OSMESA)),-lOSMesa) $(if $(filter 1,$(HAVE_EGL)),-lEGL)
$(BUILD)/tests/%$(EXE): tests/%.c tests/check.h $(HDR) $(wildcard $(GLHDR)) | $(BUILD)/tests
	$(CC) $(STD) $(WARN) $(CPPFLAGS_ALL) $(DEFS_$*) $(CFLAGS) -o $@ $< $(LDFLAGS) $(LIBS_$*) $(LDLIBS)
# tests/test_ssgen_nomem.c compiles examples/ssgen.c into itself (without --png: stb_image_write
# cannot survive a failed allocation)
$(BUILD)/tests/test_ssgen_nomem$(EXE): $(SSGEN_SRCS)

# ssgen --gl where OSMesa does not load (its library name replaced by one that does not exist):
# tests/test_gl.sh checks that it falls back to EGL. -O0: only the GL plumbing differs.
ifeq ($(GL),1)
tests: $(BUILD)/tests/ssgen_egl_only$(EXE)
endif
$(BUILD)/tests/ssgen_egl_only$(EXE): $(SSGEN_SRCS) $(HDR) $(GLHDR) | $(BUILD)/tests
	$(CC) $(STD) $(WARN) $(CPPFLAGS_ALL) $(GL_DEFS) '-DSTRATSAMP_GL_OSMESA_LIBS="libOSMesa-not-installed.so.0"' $(CFLAGS) -O0 -o $@ examples/ssgen.c $(LDFLAGS) $(GL_LIBS) $(LDLIBS)

# the build first, one job per CPU unless make was given -j itself, then tests/run.sh (which
# runs the tests one per CPU as well)
NPROC = $(shell nproc 2>/dev/null || echo 1)
test:
	@$(MAKE) --no-print-directory $(if $(filter -j% --jobserver%,$(MAKEFLAGS)),,-j$(NPROC)) all
	@BUILD=$(BUILD) bash tests/run.sh $(BUILD)

# then a path-traced frame of each kind over random's (build/bench/frames.csv), and the Python
# module against scipy.stats.qmc (examples/bench_python.py: build/bench/python.csv)
bench: $(BUILD)/benchmark$(EXE) $(BUILD)/pathtrace$(EXE) $(if $(filter 1,$(HAVE_OSMESA)),$(BUILD)/glbench$(EXE)) $(if $(filter 1,$(SO)),$(BUILD)/libstratsamp.so)
	$(BUILD)/benchmark$(EXE) $(if $(QUICK),--quick) --out $(BUILD)/bench $(if $(wildcard $(NPM_DIR)/node_modules/fast-2d-poisson-disk-sampling),--npm $(NPM_DIR))
	$(BUILD)/pathtrace$(EXE) --frame-times $(BUILD)/bench/frames.csv --size 128 --spp 64
	@if grep -qw avx2 /proc/cpuinfo 2>/dev/null; then $(MAKE) --no-print-directory $(BUILD)/benchmark-portable-avx2$(EXE) && \
	  $(BUILD)/benchmark-portable-avx2$(EXE) --renderer $(if $(QUICK),--quick) --out $(BUILD)/bench/portable-avx2; \
	  else echo "bench: no AVX2 here, so no portable-kernels-for-AVX2 comparison"; fi
	$(if $(filter 1,$(HAVE_OSMESA)),$(BUILD)/glbench$(EXE) $(if $(QUICK),--quick))
	$(if $(filter 1,$(SO)),$(PYTHON) examples/bench_python.py $(if $(QUICK),--quick) --lib $(BUILD)/libstratsamp.so --out $(BUILD)/bench)

# glbench on stratsamp_gl.h's headless EGL context (a real GPU), loading libEGL at run time (no
# EGL header or library needed to build it), and a copy of the EGL loader beside it, for
# examples/gpu_table.sh on a GPU machine
glbench-egl: $(BUILD)/glbench-egl
$(BUILD)/glbench-egl: examples/glbench.c $(HDR) $(GLHDR) | $(BUILD)
	$(CC) $(STD) $(WARN) -I. -DGLBENCH_EGL -DGLBENCH_NO_OSMESA -DSTRATSAMP_GL_DLOPEN $(CFLAGS) -o $@ examples/glbench.c $(LDFLAGS) -ldl $(LDLIBS)
	mkdir -p $(BUILD)/egl-libs
	for l in libEGL.so.1 libGLdispatch.so.0; do p=$$(ldconfig -p | awk -v l=$$l '$$1 == l && /x86-64/ {print $$NF; exit}'); [ -n "$$p" ] && cp -L "$$p" $(BUILD)/egl-libs/; done; true

# the npm peer of Bridson (needs node, npm and the network once); make bench then times it
# side by side with ss_bridson_u32
NPM_DIR ?= $(BUILD)/npm
peers:
	mkdir -p $(NPM_DIR)
	npm install --prefix $(NPM_DIR) --no-audit --no-fund --no-save fast-2d-poisson-disk-sampling@1.0.3

# examples/results/ (every measured figure, its command and the machine) and the README's
# summary table, regenerated in one run: make bench, make demo, the adaptive render, the build
# cost and tests/size.sh (QUICK=1: with make bench QUICK=1)
.PHONY: results
results:
	BUILD=$(BUILD) bash examples/results/update.sh $(if $(QUICK),--quick)

# (then, where OSMesa links, the GPU path tracer: build/render/gpu/gpu_pathtrace.csv and .png;
# its arguments in a variable, since a comma would end $(if)'s)
GPT_DEMO := --size 128 --spp 16,64 --ref-spp 4096 --out $(BUILD)/render/gpu
demo: $(BUILD)/pathtrace$(EXE) $(if $(filter 1,$(HAVE_OSMESA)),$(BUILD)/gpu_pathtrace)
	$(BUILD)/pathtrace$(EXE) --compare --size 128 --spp 16 --render-dir $(BUILD)/render
	$(BUILD)/pathtrace$(EXE) --bn-metric --size 128 --render-dir $(BUILD)/render --quiet
	$(if $(filter 1,$(HAVE_OSMESA)),$(BUILD)/gpu_pathtrace $(GPT_DEMO))
	@echo "pictures: $(BUILD)/render/"

stress: all
	@BUILD=$(BUILD) bash tests/stress.sh $(BUILD)

# the whole make test suite under ASan+UBSan (-fno-sanitize-recover=all) into $(BUILD)-asan,
# with LSan suppressions for libOSMesa's own leaks only (tests/osmesa.lsan): part 3 of stress
sanitize:
	@STRESS_SKIP="big fastmath valgrind fuzz" bash tests/stress.sh $(BUILD)

cross-test:
	@bash tests/cross.sh; a=$$?; bash tests/cross_windows.sh; b=$$?; [ $$a = 0 ] && [ $$b = 0 ]

# libFuzzer targets (tests/fuzz_*.c), run for a minute each by `make stress`
.PHONY: fuzz size
FUZZ_CC ?= clang
fuzz: $(BUILD)/fuzz/fuzz_api $(BUILD)/fuzz/fuzz_ssgen
$(BUILD)/fuzz/%: tests/%.c $(SSGEN_SRCS) $(HDR)
	mkdir -p $(BUILD)/fuzz
	$(FUZZ_CC) $(STD) -Wall -Wextra -Werror -g -O1 -fsanitize=fuzzer,address,undefined -fno-sanitize-recover=all $(CPPFLAGS_ALL) -o $@ $< $(LDLIBS)

# code size of each family at -Os (the README table)
size:
	@bash tests/size.sh

clean:
	rm -rf $(BUILD)
