/* AVR side of the simavr harness: tags the ELF with its part and clock so the
 * simulator (and `simavr` itself) runs it without -m/-f. This .mmcu section is
 * never flashed: the .hex is made with `-R .mmcu`. C, not C++: the AVR_MCU macro
 * uses C99 designated initialisers that avr-g++ 5.4 rejects. */
#include <avr_mcu_section.h>

AVR_MCU(F_CPU, TANDEM_AVR_MCU_NAME);
