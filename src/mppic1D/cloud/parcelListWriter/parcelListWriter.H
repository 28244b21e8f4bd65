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
    Foam::mppic1D::parcelListWriter

Description
    Writes the per-parcel lists of lagrangian/<cloudName>/ in OpenFOAM's
    List layout, in the case's writeFormat and writeCompression, streamed
    from the parcel arrays (no copy of them). ASCII numbers are formatted
    by std::to_chars, which is specified as printf's %.*g: the same text as
    OpenFOAM's Ostream writes at the stream's precision, without the
    iostream's locale machinery per number.

\*---------------------------------------------------------------------------*/

#ifndef mppic1D_parcelListWriter_H
#define mppic1D_parcelListWriter_H

#include "OFstream.H"
#include "IOobject.H"
#include "vector.H"

#include <charconv>
#include <cstdint>
#include <cstring>

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{
namespace mppic1D
{

/*---------------------------------------------------------------------------*\
                       Class parcelListWriter Declaration
\*---------------------------------------------------------------------------*/

class parcelListWriter
{
    // Private Data

    Foam::OFstream os_;

    //- Text or raw bytes not yet handed to the stream
    static const std::size_t bufSize_ = 1 << 16;
    char buf_[bufSize_];
    std::size_t used_;

    const int precision_;

    //- The text of the last number written in each place of a value (a
    //  scalar's one, a vector's three) and that number's bits: a parcel
    //  list repeats many numbers (a species' diameter and nParticle, the
    //  cross-section's position, the zero transverse velocity), copied
    //  rather than formed again
    struct lastNumber
    {
        std::uint64_t bits;
        int size;
        char text[32];
    };
    lastNumber last_[3];

    void flushBuffer(const bool raw)
    {
        if (raw) os_.writeRaw(buf_, used_);
        else os_.stdStream().write(buf_, used_);
        used_ = 0;
    }


public:

    //- Open the file of io and write its header
    parcelListWriter(const Foam::IOobject& io, const Foam::word& className)
    :
        os_
        (
            io.objectPath(),
            io.time().writeFormat(),
            Foam::IOstream::currentVersion,
            io.time().writeCompression()
        ),
        used_(0),
        precision_(os_.precision())
    {
        for (lastNumber& l : last_)
        {
            l.size = 0;
        }
        io.writeHeader(os_, className);
    }

    bool binary() const { return os_.format() == Foam::IOstream::BINARY; }

    //- The list of n values value(p): a scalar, vector or label each
    template<class Type, class Value>
    void writeList(const Foam::label n, const Value& value)
    {
        using namespace Foam;
        if (binary())
        {
            // UList::writeList's binary layout: size, then the contiguous
            // bytes between parentheses
            os_ << nl << n << nl;
            if (n)
            {
                os_.beginRawWrite(n*sizeof(Type));
                for (label p = 0; p < n; ++p)
                {
                    if (used_ + sizeof(Type) > bufSize_) flushBuffer(true);
                    const Type t = value(p);
                    std::memcpy(buf_ + used_, &t, sizeof(Type));
                    used_ += sizeof(Type);
                }
                flushBuffer(true);
                os_.endRawWrite();
            }
            os_ << nl;
        }
        else
        {
            os_ << n << nl << token::BEGIN_LIST << nl;
            for (label p = 0; p < n; ++p)
            {
                if (used_ + 128 > bufSize_) flushBuffer(false);
                append(value(p));
                buf_[used_++] = '\n';
            }
            flushBuffer(false);
            os_ << token::END_LIST << nl;
        }
        IOobject::writeEndDivider(os_);
    }

    //- The "positions" list of a passiveParticleCloud: position and cell
    //  per parcel, laid out as particle::writePosition does
    template<class Position>
    void writePositions(const Foam::label n, const Position& position)
    {
        using namespace Foam;
        os_ << n << nl << token::BEGIN_LIST << nl;
        for (label p = 0; p < n; ++p)
        {
            vector x;
            label cell;
            position(p, x, cell);
            if (binary())
            {
                // particle::positionsCompat1706 up to its facei
                char raw[sizeof(vector) + sizeof(label)];
                std::memcpy(raw, &x, sizeof(vector));
                std::memcpy(raw + sizeof(vector), &cell, sizeof(label));
                os_.write(raw, sizeof(raw));
                os_ << nl;
            }
            else
            {
                if (used_ + 192 > bufSize_) flushBuffer(false);
                append(x);
                buf_[used_++] = ' ';
                append(cell);
                buf_[used_++] = '\n';
            }
        }
        if (!binary()) flushBuffer(false);
        os_ << token::END_LIST << nl;
        IOobject::writeEndDivider(os_);
    }


private:

    //- Number v in place i of its value
    void append(const Foam::scalar v, const int i = 0)
    {
        lastNumber& l = last_[i];
        std::uint64_t bits;
        std::memcpy(&bits, &v, sizeof(bits));
        if (l.size == 0 || bits != l.bits)
        {
            // (at most 25 characters: %.*g of 17 digits; the buffer has
            // 128 free when a value is appended)
            const int n = std::to_chars
            (
                buf_ + used_, buf_ + bufSize_, v,
                std::chars_format::general, precision_
            ).ptr - (buf_ + used_);
            if (n <= int(sizeof(l.text)))
            {
                l.bits = bits;
                l.size = n;
                std::memcpy(l.text, buf_ + used_, n);
            }
            used_ += n;
            return;
        }
        std::memcpy(buf_ + used_, l.text, l.size);
        used_ += l.size;
    }

    void append(const Foam::label v)
    {
        used_ = std::to_chars(buf_ + used_, buf_ + bufSize_, v).ptr - buf_;
    }

    void append(const Foam::vector& v)
    {
        buf_[used_++] = '(';
        append(v.x(), 0);
        buf_[used_++] = ' ';
        append(v.y(), 1);
        buf_[used_++] = ' ';
        append(v.z(), 2);
        buf_[used_++] = ')';
    }
};


} // End namespace mppic1D
} // End namespace Foam

#endif

// ************************************************************************* //
