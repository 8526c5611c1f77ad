/* board_netduino.c - Netduino Plus 2 (STM32F405, Cortex-M4F) under QEMU: TIM2, a 32-bit
 * timer, runs with prescaler 0, which with -icount shift=0 counts one per instruction; the
 * FPU is switched on before main; the LED is PA10. */
#include "board.h"

#define REG(a) (*(volatile uint32_t *)(a))
#define RCC_AHB1ENR REG(0x40023830)
#define RCC_APB1ENR REG(0x40023840)
#define TIM2_CR1 REG(0x40000000)
#define TIM2_PSC REG(0x40000028)
#define TIM2_ARR REG(0x4000002c)
#define TIM2_EGR REG(0x40000014)
#define TIM2_CNT REG(0x40000024)
#define GPIOA_MODER REG(0x40020000)
#define GPIOA_ODR REG(0x40020014)
#define CPACR REG(0xe000ed88)

void board_init(void)
{
    CPACR |= 0xfu << 20; /* CP10, CP11: the FPU */
    __asm__ volatile("dsb\n isb");
    RCC_APB1ENR |= 1u;   /* TIM2 */
    RCC_AHB1ENR |= 1u;   /* GPIOA */
    TIM2_PSC = 0;
    TIM2_ARR = 0xffffffffu;
    TIM2_EGR = 1;
    TIM2_CR1 = 1;
    GPIOA_MODER = (GPIOA_MODER & ~(3u << 20)) | (1u << 20);
}

uint32_t board_counter(void) { return TIM2_CNT; }
uint32_t board_counter_scale(void) { return 1000; }
void board_led(int on) { if (on) GPIOA_ODR |= 1u << 10; else GPIOA_ODR &= ~(1u << 10); }
const char *board_name(void) { return "m4f"; }
