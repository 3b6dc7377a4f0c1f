// Spoonful - firmware for a low-cost feeding robot: an Arduino Uno with the Braccio arm and
// shield holding a spoon, an HC-06 Bluetooth module and a SparkFun ZX distance sensor.
//
// Wiring (as in the paper):
//   ZX sensor   VCC -> 5V, GND -> GND, DR -> D2, CL -> A5 (SCL), DA -> A4 (SDA)
//   HC-06       RX <- TX (D1), TX -> RX (D0), VCC -> 5V, GND -> GND
//   Braccio     the shield on the Uno; servo and soft-start pins in uno_pins.h
// Unplug the HC-06 from D0/D1 while uploading: the USB upload uses the same lines.
//
// Build: open this folder in the Arduino IDE, board "Arduino Uno", Verify/Upload. Nothing
// else to install: the sketch drives the servos, the UART and I2C itself (no Servo, Wire or
// Serial). Debian's arduino-core-avr also needs -DDECIMAL_DIG=__DECIMAL_DIG__ in
// compiler.cpp.extra_flags (a quirk of that core, see firmware/avr/build.sh, which builds
// this sketch the same way from the command line).
//
// The feeding logic lives in src/ (portable C++, shared with the host simulator and tests);
// the Uno hardware layer is the uno_*.h / uno_*.cpp files beside this one.
#include "src/codegen.h" // first: see src/codegen.h
#include "uno_hal.h"
#include "src/robot.h"

// Serial speed: 9600 is the HC-06 default; 115200 works too once the module is set to it.
#ifndef SPOONFUL_BAUD
#define SPOONFUL_BAUD 9600
#endif
static_assert(uno::uartBaudOk(SPOONFUL_BAUD), "SPOONFUL_BAUD cannot be made within 2.5% at 16 MHz");

static UnoHal hal;
static spoonful::Robot robot; // static, no heap, no constructor code: the whole state is in .bss

// A main() of its own rather than setup() and loop(): the core's main() would first run its
// init(), which sets up Timer0 for millis() and PWM and interrupts every millisecond. The sketch
// uses neither (its clock is the servo timer's, every timer is set up by its own driver), and
// leaving the core's timekeeping out spares the Uno's flash some 150 bytes.
// OS_main: main() never returns and is entered with interrupts off (avr-libc's start-up clears
// SREG, and the reset-flag capture in .init3 leaves it so), so its prologue need not save the
// frame pointer nor guard the stack pointer's change: 10 B less.
__attribute__((OS_main)) int main()
{
    hal.begin(uno::uartUbrr(SPOONFUL_BAUD));
    robot.begin(hal);
    for (;;)
        robot.poll();
}
