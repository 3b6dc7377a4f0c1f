// platform.h - the little that differs between the Uno and the host build.
//
// On the AVR, string literals and constant tables would be copied into the 2 KB of SRAM at
// start-up unless they are placed in flash and read with pgm_read_byte. The portable logic
// marks such data with SF_FLASH and reads it with sf_flash_byte(); on the host both are plain.
// This is avr-libc, not Arduino.h: the logic stays free of the Arduino core.
#ifndef SPOONFUL_PLATFORM_H
#define SPOONFUL_PLATFORM_H

#include <stdint.h>
#include <stddef.h>

#if defined(__AVR__)
#include <avr/pgmspace.h>
#define SF_FLASH PROGMEM
#define SF_STR(s) (reinterpret_cast<const char *>(PSTR(s)))
static inline uint8_t sf_flash_byte(const void *p) { return pgm_read_byte(p); }
static inline uint16_t sf_flash_word(const void *p) { return pgm_read_word(p); }
#else
#define SF_FLASH
#define SF_STR(s) (s)
static inline uint8_t sf_flash_byte(const void *p) { return *static_cast<const uint8_t *>(p); }
static inline uint16_t sf_flash_word(const void *p)
{
    const uint8_t *b = static_cast<const uint8_t *>(p);
    return static_cast<uint16_t>(b[0] | (b[1] << 8)); // both targets are little-endian
}
#endif

#endif
