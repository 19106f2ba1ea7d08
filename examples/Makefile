# SPDX-License-Identifier: GPL-3.0-or-later
# A downstream build: everything about libsqwell comes from pkg-config
# (-lm is for the example's own pow()).
#   make            flow_curve, against the shared library
#   make static     flow_curve_static, a fully static binary
PKG_CONFIG ?= pkg-config
CC         ?= cc
CFLAGS     ?= -O2 -Wall -Wextra -Werror -std=c11

all: flow_curve
static: flow_curve_static

flow_curve: flow_curve.c
	$(CC) $(CFLAGS) -o $@ flow_curve.c $$($(PKG_CONFIG) --cflags --libs sqwell) -lm

flow_curve_static: flow_curve.c
	$(CC) $(CFLAGS) -static -o $@ flow_curve.c $$($(PKG_CONFIG) --static --cflags --libs sqwell) -lm

clean:
	rm -f flow_curve flow_curve_static

.PHONY: all static clean
