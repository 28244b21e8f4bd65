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

Class
    Foam::mppic1D::numberFormat

Description
    The number formatting of the streams OpenFOAM writes its files with
    (fields, sets, dictionaries), with doubles formed by std::to_chars.
    An std::ostream formats a double by its locale's std::num_put facet,
    which in libstdc++ calls vsnprintf with %.*g (or %.*f, %.*e): at
    writePrecision 17 that is an exact multi-precision conversion of about
    a microsecond a number, much of the cost of a write time of a small
    column. std::to_chars is specified as printf in the "C" locale with
    the given precision, and is several times faster: this facet forms
    the same characters with it. Streams whose flags ask for more than the
    precision and one of the three formats (showpos, showpoint, uppercase,
    hexfloat, a field width) are formatted by std::num_put itself.

    install() makes the facet part of the global locale, which every
    stream constructed afterwards takes (OFstream, OStringStream); streams
    that exist already (std::cout of the log) keep theirs.

SourceFiles
    numberFormat.C

\*---------------------------------------------------------------------------*/

#ifndef mppic1D_numberFormat_H
#define mppic1D_numberFormat_H

#include <locale>

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{
namespace mppic1D
{

/*---------------------------------------------------------------------------*\
                        Class numberFormat Declaration
\*---------------------------------------------------------------------------*/

class numberFormat
:
    public std::num_put<char>
{
protected:

    // Protected Member Functions

        //- A double as std::num_put writes it
        virtual iter_type do_put
        (
            iter_type out,
            std::ios_base& io,
            char fill,
            double v
        ) const;


public:

    // Static Member Functions

        //- Make the facet part of the global locale (once; a global
        //  locale whose numbers are not the "C" locale's is left as it is)
        static void install();
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace mppic1D
} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
