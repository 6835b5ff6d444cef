/* fuzz_sensor_matrix.c - libFuzzer target for the matrix frame reader
 * (formats/sensor_matrix.c), the format forced; body in fuzz_sensor.h. */
#include "fuzz_sensor.h"

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size);
int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size)
{
    return fuzz_sensor_format(data, size, SNS_MATRIX, 0.01);
}
