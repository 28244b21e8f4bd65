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
    Foam::mppic1D::logLine

Description
    One line of the per-step log, formed in a buffer and written to an
    Ostream at once. The log's numbers are those Info writes (printf's
    %g: six significant digits, trailing zeros dropped), formed without
    printf: an exact conversion costs about a microsecond a number, and a
    step of a small column writes eight. The digits come from the number
    times a power of ten in long double; they differ from printf's only
    where that product lies within its rounding error (2^-64) of a tie
    between two last digits. Numbers outside 1e-20 .. 1e20, and those
    that are not finite, are formed by snprintf.

SourceFiles
    logLine.C

\*---------------------------------------------------------------------------*/

#ifndef mppic1D_logLine_H
#define mppic1D_logLine_H

#include "scalar.H"
#include "OSstream.H"
#include <cstring>

namespace Foam
{
namespace mppic1D
{

/*---------------------------------------------------------------------------*\
                           Class logLine Declaration
\*---------------------------------------------------------------------------*/

class logLine
{
    // Private Data

        //- The text (truncated at capacity) and its end
        static const int capacity = 512;
        char text_[capacity];
        int size_;


public:

    // Static Member Functions

        //- Write x as printf's %g does into buf (24 characters at least);
        //  return the number of characters
        static int formatG(char* buf, const double x);


    // Constructors

        logLine()
        :
            size_(0)
        {}


    // Member Functions

        //- The text so far (null-terminated)
        const char* c_str()
        {
            text_[size_] = '\0';
            return text_;
        }

        //- Start the line again, empty
        void clear() { size_ = 0; }

        //- The text so far and its length
        const char* data() const { return text_; }
        int size() const { return size_; }

        //- Append s (inline: the length of a literal is known when
        //  compiled)
        logLine& operator<<(const char* s)
        {
            const int n = int(std::strlen(s));
            const int m = n < capacity - 1 - size_ ? n : capacity - 1 - size_;
            std::memcpy(text_ + size_, s, m);
            size_ += m;
            return *this;
        }

        logLine& operator<<(const double x);
};


//- Write the line's text (straight to the std::ostream: Ostream's
//  write of a string counts its newlines first, a pass over the text)
inline OSstream& operator<<(OSstream& os, const logLine& line)
{
    os.stdStream().write(line.data(), line.size());
    return os;
}


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace mppic1D
} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
