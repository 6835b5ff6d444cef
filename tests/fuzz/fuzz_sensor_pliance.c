/* fuzz_sensor_pliance.c - libFuzzer target for the pliance frame reader
 * (formats/sensor_pliance.c), the format forced; body in fuzz_sensor.h. */
#include "fuzz_sensor.h"

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size);
int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size)
{
    return fuzz_sensor_format(data, size, SNS_PLIANCE, 0);
}
