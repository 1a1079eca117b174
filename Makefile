# Friendly front end over the CMake presets. Every entry point installs missing
# Debian packages first (scripts/bootstrap is idempotent and quiet when all is there).
SHELL := /bin/bash
.DEFAULT_GOAL := help

.PHONY: help bootstrap demo test asan fuzz firmware firmware-644p flash arm bench bench-grid format format-check clean

help:
	@echo "make demo           simulate leader and follower: the paper's Tables I-IV, figures (demo-results/)"
	@echo "make test           build host + AVR + ARM and run every test (labels host, avr, arm)"
	@echo "make firmware       build the leader firmware (build/avr, AVR_MCU=atmega1284p)"
	@echo "make firmware-644p  build the leader firmware for the ATmega644P"
	@echo "make flash          build and flash it with avrdude: PROGRAMMER=arduino PORT=/dev/ttyUSB0"
	@echo "                    PART=m1284p (m644p: the 644P image) BAUD=115200; FLASH_DRY_RUN=1 prints"
	@echo "                    the avrdude command instead (docs/hardware.md: wiring, fuses)"
	@echo "make arm            build the static armel AR.Drone programs (build/arm)"
	@echo "make bench          run the benchmarks and print their figures"
	@echo "make bench-grid     the scenario grid at full size: 10 000 + 10 000 frames per cell, every"
	@echo "                    core (about 1.5 h on 2 idle cores; GRID_FRAMES=N for fewer)"
	@echo "make asan           host build and tests under ASan + UBSan (build/asan)"
	@echo "make fuzz           run every libFuzzer target FUZZ_SECONDS (default 60) on its corpus"
	@echo "make format         clang-format every source file in place"

bootstrap:
	@scripts/bootstrap

demo:
	@scripts/bootstrap demo
	@scripts/demo

# The host tests (with every fuzz corpus replayed), then a short mutation run of each
# fuzz target (docs/reliability.md).
test: bootstrap
	cmake --preset host
	cmake --build --preset host
	ctest --preset host
	scripts/fuzz $(TEST_FUZZ_SECONDS)

TEST_FUZZ_SECONDS ?= 20
FUZZ_SECONDS ?= 60

fuzz: bootstrap
	scripts/fuzz $(FUZZ_SECONDS)

# Every host test under ASan + UBSan (docs/reliability.md): -j2, the tests labelled
# realtime one at a time (RUN_SERIAL). CI runs it after make test (.ci/run).
asan:
	@scripts/bootstrap asan
	cmake --preset asan
	cmake --build --preset asan
	ctest --preset asan

firmware: bootstrap
	cmake --preset avr
	cmake --build --preset avr

firmware-644p: bootstrap
	cmake --preset avr-644p
	cmake --build --preset avr-644p

# Flashing (docs/hardware.md). PORT empty: /dev/ttyUSB0, or usb for USB programmers.
PROGRAMMER ?= arduino
PORT ?=
PART ?= m1284p
BAUD ?= 115200
FLASH_DRY_RUN ?=
FLASH_644P := $(filter m644p atmega644p,$(PART))
FLASH_HEX := $(if $(FLASH_644P),build/avr-644p/bin/leader.hex,build/avr/bin/leader.hex)

# tandem (which checks the port and the image) comes from the host-only build; the first
# build of it takes minutes, so its progress is shown rather than discarded.
flash: $(if $(FLASH_644P),firmware-644p,firmware)
	@echo "make flash: building tandem (build/host-only; minutes the first time, seconds after)"
	@cmake --preset host-only >/dev/null
	@cmake --build --preset host-only --target tandem
	build/host-only/bin/tandem flash --programmer '$(PROGRAMMER)' $(if $(PORT),--port '$(PORT)') \
	  --part '$(PART)' --baud '$(BAUD)' --hex '$(FLASH_HEX)' $(if $(FLASH_DRY_RUN),--dry-run)

arm: bootstrap
	cmake --preset arm
	cmake --build --preset arm

bench:
	@scripts/bootstrap bench
	cmake --preset host
	cmake --build --preset host --target bench
	scripts/run-benchmarks build/host

# The detection goal's own sample size (docs/vision.md, "Scenario grid"): 680 000 renders.
GRID_FRAMES ?= 10000
bench-grid:
	@scripts/bootstrap
	cmake --preset host
	cmake --build --preset host --target bench_vision_grid
	mkdir -p build/host/bench-results
	set -o pipefail; build/host/bin/bench_vision_grid --frames $(GRID_FRAMES) \
	  --seed-base 30000000000 --seeds | tee build/host/bench-results/vision_grid_full.txt

format:
	scripts/format

format-check:
	scripts/format --check

clean:
	rm -rf build
