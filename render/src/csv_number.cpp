// Shortest round-trip number formatting through double-conversion (csv_number.h).
#include "csv_number.h"

#include <double-conversion/double-to-string.h>

using double_conversion::DoubleToStringConverter;
using double_conversion::StringBuilder;

namespace
{
// Plain decimals from 1e-4 to 1e21 (%g switches at 1e-4 too), exponents beyond ("1e-7",
// "1.5e+22"); NaN and infinities as C's printf writes them, so strtod reads them back.
const DoubleToStringConverter &converter()
{
    static const DoubleToStringConverter c(DoubleToStringConverter::EMIT_POSITIVE_EXPONENT_SIGN,
                                           "inf", "nan", 'e', -4, 21, 0, 0);
    return c;
}
} // namespace

extern "C" int rnd_csv_number(double v, char *buf)
{
    StringBuilder sb(buf, RND_CSV_NUMBER_MAX + 1);
    converter().ToShortest(v, &sb);
    const int n = sb.position();
    sb.Finalize();
    return n;
}
