/* fuzz_sensor_tekscan.c - libFuzzer target for the tekscan frame reader
 * (formats/sensor_tekscan.c), the format forced; body in fuzz_sensor.h. */
#include "fuzz_sensor.h"

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size);
int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size)
{
    return fuzz_sensor_format(data, size, SNS_TEKSCAN, 0);
}
