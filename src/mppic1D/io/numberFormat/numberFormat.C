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

#include "numberFormat.H"
#include <algorithm>
#include <charconv>

// * * * * * * * * * * * * * * Protected Member Functions  * * * * * * * * * //

Foam::mppic1D::numberFormat::iter_type Foam::mppic1D::numberFormat::do_put
(
    iter_type out,
    std::ios_base& io,
    char fill,
    double v
) const
{
    typedef std::ios_base ios;
    const ios::fmtflags flags = io.flags();
    const ios::fmtflags field = flags & ios::floatfield;
    if
    (
        (flags & (ios::showpos | ios::showpoint | ios::uppercase))
     || field == ios::floatfield
     || io.width() > 0
    )
    {
        return std::num_put<char>::do_put(out, io, fill, v);
    }

    // libstdc++'s conversion: the stream's precision, 6 if negative
    const int precision = io.precision() < 0 ? 6 : int(io.precision());
    const std::chars_format format =
        field == ios::fixed ? std::chars_format::fixed
      : field == ios::scientific ? std::chars_format::scientific
      : std::chars_format::general;

    // (a buffer too short for a fixed format of a large number: num_put)
    char buf[128];
    const std::to_chars_result r =
        std::to_chars(buf, buf + sizeof(buf), v, format, precision);
    if (r.ec != std::errc())
    {
        return std::num_put<char>::do_put(out, io, fill, v);
    }
    return std::copy(buf, r.ptr, out);
}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

void Foam::mppic1D::numberFormat::install()
{
    const std::locale global;
    if (std::has_facet<numberFormat>(global))
    {
        return;
    }

    // to_chars writes the "C" locale's numbers: a '.' and no grouping
    const std::numpunct<char>& punct =
        std::use_facet<std::numpunct<char>>(global);
    if (punct.decimal_point() != '.' || !punct.grouping().empty())
    {
        return;
    }
    std::locale::global(std::locale(global, new numberFormat));
}


// ************************************************************************* //
