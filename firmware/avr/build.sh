#!/usr/bin/env bash
# build.sh - builds the Spoonful sketch for the Arduino Uno the way the Arduino IDE does, and
# checks that it fits.
#
#   firmware/avr/build.sh [outdir]
#
# Uses Debian's gcc-avr, avr-libc and arduino-core-avr (the core at $ARDUINO_AVR, default
# /usr/share/arduino/hardware/arduino/avr). Like the IDE it compiles the core into core.a,
# copies the sketch folder, compiles the .ino as C++ with <Arduino.h> included first, every
# .c/.cpp/.S at the sketch root and under src/, links with LTO and --gc-sections, and makes a
# .hex. The compiler flags are those of the core's platform.txt and the uno entry of
# boards.txt, except -std=gnu++14 for C++ (the IDE's default is gnu++11) and -Wall -Wextra
# for the sketch's own files. Warnings go to stderr; stdout gets exactly two lines:
#   flash: N bytes (of 32256)
#   static SRAM: N bytes (of 2048)
# It fails on a compiler error, or when flash > 24000 or static SRAM > 1400 bytes (the
# project's budgets: room for growth, and for the stack; the image is 23,280 B, 1,016 B). The
# sources carry the code generation options that pay (src/codegen.h), since the flags here
# are the IDE's and stay as they are. docs/figures.md says where the bytes went and where they
# were won back.
# The chip itself holds 32,256 B beside the bootloader.
#
# Environment (all optional): SPOONFUL_SKETCH (sketch folder, default ../spoonful),
# SPOONFUL_CXXSTD (default gnu++14; gnu++11 shows what a stock IDE would say),
# SPOONFUL_DEFINES (extra flags for the sketch, e.g. -DSPOONFUL_BAUD=115200).
set -euo pipefail

here=$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)
sketch_dir=$(cd "${SPOONFUL_SKETCH:-$here/../spoonful}" && pwd)
out=${1:-${TMPDIR:-/tmp}/spoonful-uno}
core_root=${ARDUINO_AVR:-/usr/share/arduino/hardware/arduino/avr}
cxxstd=${SPOONFUL_CXXSTD:-gnu++14}
read -r -a extra_defines <<< "${SPOONFUL_DEFINES:-}"
flash_limit=24000
sram_limit=1400

die() { echo "build.sh: $*" >&2; exit 1; }

for tool in avr-gcc avr-g++ avr-gcc-ar avr-objcopy avr-size; do
    command -v "$tool" > /dev/null || die "$tool not found: install gcc-avr avr-libc arduino-core-avr"
done
[[ -f $core_root/platform.txt && -f $core_root/boards.txt ]] \
    || die "no Arduino AVR core at $core_root: install arduino-core-avr (or set ARDUINO_AVR)"

# The uno entry of boards.txt.
board() {
    local v
    v=$(sed -n "s/^uno\.$1=//p" "$core_root/boards.txt" | head -n 1 | tr -d '\r')
    [[ -n $v ]] || die "boards.txt has no uno.$1"
    printf '%s' "$v"
}
mcu=$(board build.mcu)
f_cpu=$(board build.f_cpu)
board_name=$(board build.board)
core_name=$(board build.core)
variant=$(board build.variant)
flash_max=$(board upload.maximum_size)
sram_max=$(board upload.maximum_data_size)

name=$(basename "$sketch_dir")
[[ -f $sketch_dir/$name.ino ]] || die "no $name.ino in $sketch_dir"

core_dir=$core_root/cores/$core_name
variant_dir=$core_root/variants/$variant
common=(-mmcu="$mcu" -DF_CPU="$f_cpu" -DARDUINO=10807 -DARDUINO_"$board_name" -DARDUINO_ARCH_AVR
        -DDECIMAL_DIG=__DECIMAL_DIG__ -I"$core_dir" -I"$variant_dir")
# platform.txt: compiler.c.flags, compiler.cpp.flags, compiler.S.flags (warnings set below).
cflags=(-c -g -Os -std=gnu11 -ffunction-sections -fdata-sections -MMD -flto -fno-fat-lto-objects)
cxxflags=(-c -g -Os -std="$cxxstd" -fpermissive -fno-exceptions -ffunction-sections -fdata-sections
          -fno-threadsafe-statics -Wno-error=narrowing -MMD -flto)
sflags=(-c -g -x assembler-with-cpp -flto -MMD)

# compile SOURCE OBJECT WARNINGS... : one translation unit, by its extension.
compile() {
    local src=$1 obj=$2
    shift 2
    mkdir -p "$(dirname "$obj")"
    case $src in
        *.c) avr-gcc "${cflags[@]}" "$@" "${common[@]}" "$src" -o "$obj" ;;
        *.cpp) avr-g++ "${cxxflags[@]}" "$@" "${common[@]}" "$src" -o "$obj" ;;
        *.S) avr-gcc "${sflags[@]}" "$@" "${common[@]}" "$src" -o "$obj" ;;
        *) die "cannot compile $src" ;;
    esac || die "compiling $src failed"
}

mkdir -p "$out"
out=$(cd "$out" && pwd)

# 1. The core, as the IDE's core.a (its warnings are not ours: -w, as the IDE's default).
rm -rf "$out/core"
mkdir -p "$out/core"
core_objs=()
while IFS= read -r src; do
    obj=$out/core/$(basename "$src").o
    compile "$src" "$obj" -w
    core_objs+=("$obj")
done < <(find "$core_dir" -maxdepth 1 \( -name '*.c' -o -name '*.cpp' -o -name '*.S' \) | sort)
avr-gcc-ar rcs "$out/core/core.a" "${core_objs[@]}"

# 2. The sketch: a copy of the folder (so that nothing outside it can be included), the .ino
# turned into a .cpp with Arduino.h first.
rm -rf "$out/sketch" "$out/obj"
mkdir -p "$out/sketch"
cp -rL "$sketch_dir" "$out/sketch/$name"
work=$out/sketch/$name
{
    echo '#include <Arduino.h>'
    echo "#line 1 \"$sketch_dir/$name.ino\""
    cat "$work/$name.ino"
} > "$work/$name.ino.cpp"
rm "$work/$name.ino"

# In the IDE's order, which is also the order they are linked in: the .ino first, then the
# folder's other files, then src/'s. What LTO makes of them depends on it (by 26 B once).
sketch_objs=()
while IFS= read -r src; do
    rel=${src#"$work"/}
    obj=$out/obj/$rel.o
    compile "$src" "$obj" -Wall -Wextra "${extra_defines[@]}"
    sketch_objs+=("$obj")
done < <(echo "$work/$name.ino.cpp"
         find "$work" -maxdepth 1 -type f \( -name '*.c' -o -name '*.cpp' -o -name '*.S' \) \
             ! -name "$name.ino.cpp" | sort
         [[ -d $work/src ]] && find "$work/src" -type f \( -name '*.c' -o -name '*.cpp' -o -name '*.S' \) | sort)

# 3. Link (platform.txt: recipe.c.combine.pattern), hex and eeprom images.
elf=$out/$name.ino.elf
avr-gcc -w -Os -g -flto -fuse-linker-plugin -Wl,--gc-sections -mmcu="$mcu" -o "$elf" \
    "${sketch_objs[@]}" "$out/core/core.a" -L"$out" -lm || die "linking failed"
avr-objcopy -O ihex -R .eeprom "$elf" "$out/$name.ino.hex"
avr-objcopy -O ihex -j .eeprom --set-section-flags=.eeprom=alloc,load --no-change-warnings \
    --change-section-lma .eeprom=0 "$elf" "$out/$name.ino.eep"

# 4. Size: flash = .text + .data (initial values live in flash), static SRAM = .data + .bss +
# .noinit (the IDE's own size regexes).
section() { avr-size -A "$elf" | awk -v s="$1" '$1 == s { print $2; found = 1 } END { if (!found) print 0 }'; }
text=$(section .text)
data=$(section .data)
bss=$(section .bss)
noinit=$(section .noinit)
flash=$((text + data))
sram=$((data + bss + noinit))
echo "flash: $flash bytes (of $flash_max)"
echo "static SRAM: $sram bytes (of $sram_max)"

status=0
if ((flash > flash_limit)); then
    echo "build.sh: FAIL: flash $flash bytes is over the budget of $flash_limit" >&2
    status=1
fi
if ((sram > sram_limit)); then
    echo "build.sh: FAIL: static SRAM $sram bytes is over the budget of $sram_limit" \
        "(the stack needs the rest of the 2048)" >&2
    status=1
fi
exit $status
