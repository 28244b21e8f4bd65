/*---------------------------------------------------------------------------*\
  =========                 |
  \\      /  F ield         | OpenFOAM: The Open Source CFD Toolbox
   \\    /   O peration     |
    \\  /    A nd           | mppicDenseFoam: 1D MP-PIC for dense
     \\/     M anipulation  | particulate flows (Andrews & O'Rourke 1996)
-------------------------------------------------------------------------------
License
    This file is part of mppicDenseFoam, built on OpenFOAM.

    mppicDenseFoam is free software: you can redistribute it and/or modify it
    under the terms of the GNU General Public License as published by the
    Free Software Foundation, either version 3 of the License, or (at your
    option) any later version. See <http://www.gnu.org/licenses/>.

\*---------------------------------------------------------------------------*/

#include "logLine.H"
#include <cmath>
#include <cstdio>
#include <cstring>

// * * * * * * * * * * * * * * * Static Functions  * * * * * * * * * * * * * //

int Foam::mppic1D::logLine::formatG(char* buf, const double x)
{
    const double a = std::fabs(x);
    if (!(a >= 1e-20 && a <= 1e20))
    {
        return x == 0 && !std::signbit(x)
            ? (buf[0] = '0', 1)
            : std::snprintf(buf, 24, "%g", x);
    }

    // Powers of ten to 10^27 are exact in long double (5^27 < 2^64)
    static const long double pow10[28] =
    {
        1e0L, 1e1L, 1e2L, 1e3L, 1e4L, 1e5L, 1e6L, 1e7L, 1e8L, 1e9L, 1e10L,
        1e11L, 1e12L, 1e13L, 1e14L, 1e15L, 1e16L, 1e17L, 1e18L, 1e19L,
        1e20L, 1e21L, 1e22L, 1e23L, 1e24L, 1e25L, 1e26L, 1e27L
    };

    // Decimal exponent e (10^e <= a < 10^(e + 1)) and the six digits m,
    // rounded to nearest (ties to even, as printf in the default mode).
    // From the binary exponent (2^(b - 1) <= a < 2^b) the first guess is
    // e or e - 1, never above: the passes step up to e before any other
    // exponent can take the digits
    int b = 0;
    std::frexp(a, &b);
    int e = int(std::floor((b - 1)*0.30102999566398119521));
    long long m = 0;
    for (int pass = 0; pass < 3; ++pass)
    {
        const int k = 5 - e;
        const long double s =
            k >= 0 ? a*pow10[k] : static_cast<long double>(a)/pow10[-k];
        m = std::llrint(s);
        if (m >= 1000000) { ++e; continue; }
        if (m < 100000) { --e; continue; }
        break;
    }
    if (m >= 1000000 || m < 100000)
    {
        return std::snprintf(buf, 24, "%g", x);
    }

    char digits[6];
    for (int i = 5; i >= 0; --i)
    {
        digits[i] = char('0' + m%10);
        m /= 10;
    }
    int nd = 6;
    while (nd > 1 && digits[nd - 1] == '0') --nd;

    int n = 0;
    if (x < 0) buf[n++] = '-';
    if (e < -4 || e >= 6)
    {
        buf[n++] = digits[0];
        if (nd > 1)
        {
            buf[n++] = '.';
            for (int i = 1; i < nd; ++i) buf[n++] = digits[i];
        }
        buf[n++] = 'e';
        buf[n++] = e < 0 ? '-' : '+';
        const int ae = e < 0 ? -e : e;
        buf[n++] = char('0' + ae/10);
        buf[n++] = char('0' + ae%10);
    }
    else if (e >= 0)
    {
        for (int i = 0; i <= e; ++i) buf[n++] = digits[i];
        if (nd > e + 1)
        {
            buf[n++] = '.';
            for (int i = e + 1; i < nd; ++i) buf[n++] = digits[i];
        }
    }
    else
    {
        buf[n++] = '0';
        buf[n++] = '.';
        for (int i = 0; i < -e - 1; ++i) buf[n++] = '0';
        for (int i = 0; i < nd; ++i) buf[n++] = digits[i];
    }
    return n;
}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

Foam::mppic1D::logLine& Foam::mppic1D::logLine::operator<<(const double x)
{
    if (size_ + 24 < capacity)
    {
        size_ += formatG(text_ + size_, x);
    }
    return *this;
}


// ************************************************************************* //
