/* fuzz_sensor_xsensor.c - libFuzzer target for the xsensor frame reader
 * (formats/sensor_xsensor.c), the format forced; body in fuzz_sensor.h. */
#include "fuzz_sensor.h"

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size);
int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size)
{
    return fuzz_sensor_format(data, size, SNS_XSENSOR, 0);
}
