/* fuzz_sensor_pliance.c - libFuzzer target for the pliance frame reader
 * (formats/sensor_pliance.c), the format forced; body in fuzz_sensor.h. */
#include "fuzz_sensor.h"

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size);
int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size)
{
    struct sns_options o;
    sns_options_init(&o);
    o.format = SNS_PLIANCE;
    return fuzz_sensor(data, size, &o);
}
