/* fuzz_sensor_json.c - libFuzzer target for the PoPu JSON frame reader
 * (formats/sensor_json.c), the format forced; body in fuzz_sensor.h. */
#include "fuzz_sensor.h"

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size);
int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size)
{
    return fuzz_sensor_format(data, size, SNS_JSON, 0.01);
}
