// codegen.h - code generation options for the Uno image, included first by every source of
// the sketch (the .ino too).
//
// The Arduino IDE compiles the sketch with its own fixed flags (-Os, LTO), so options that make
// the image smaller have to travel in the sources. Each option below was measured with
// firmware/avr/build.sh (docs/figures.md): together they take 188 B off the image. Every translation
// unit must carry the same options: GCC does not inline a function into one compiled with
// other options, so a source without this header would cost more than it saves.
// Only code generation changes, never what the code does: no loop invariants moved out of
// loops (at the RTL and the tree level: the AVR has few registers to hold them), calls in tail
// position kept as calls, switches as compares rather than jump tables, no shrink-wrapping, no
// partial redundancy elimination, no discovery of pure and const functions. Each was kept only
// where the image, with the others, came out smaller. Not for the host build.
#ifndef SPOONFUL_CODEGEN_H
#define SPOONFUL_CODEGEN_H

#if defined(__AVR__)
#pragma GCC optimize("no-move-loop-invariants", "no-optimize-sibling-calls", "no-jump-tables", \
                     "no-shrink-wrap", "no-ipa-pure-const", "no-tree-pre", "no-tree-loop-im")
#endif

#endif
