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

Description

\*---------------------------------------------------------------------------*/

#include "columnTime.H"
#include "timeControlFunctionObject.H"
#include "profiling.H"
#include <charconv>

// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::mppic1D::columnTime::columnTime
(
    const word& ctrlDictName,
    const argList& args
)
:
    Time(ctrlDictName, args)
{}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

int Foam::mppic1D::columnTime::formatName
(
    char* buf,
    const int size,
    const scalar t
)
{
    // The ostringstream's floatfield as printf's conversion: none is %g
    const std::chars_format f =
        format_ == fixed ? std::chars_format::fixed
      : format_ == scientific ? std::chars_format::scientific
      : std::chars_format::general;
    const std::to_chars_result r =
        std::to_chars(buf, buf + size, t, f, precision_);
    return r.ec == std::errc() ? int(r.ptr - buf) : -1;
}


bool Foam::mppic1D::columnTime::functionsAtWritesOnly() const
{
    const functionObjectList& functions = functionObjects();
    forAll(functions, i)
    {
        const functionObjects::timeControl* tc =
            dynamic_cast<const functionObjects::timeControl*>(&functions[i]);
        if
        (
            !tc
         || tc->executeControl().control() != timeControl::ocWriteTime
         || tc->writeControl().control() != timeControl::ocWriteTime
        )
        {
            return false;
        }
    }
    return true;
}


bool Foam::mppic1D::columnTime::run() const
{
    // The steps at which Time::run only reads modified files and calls
    // functionObjectList::execute, whose timeControls then act only at a
    // write time (the function objects are read at the first step, and
    // executed and ended at the last)
    const bool quiet =
        timeIndex_ != startTimeIndex_ && !subCycling_ && !writeTime()
     && value() < endTime_ - 0.5*deltaT_ && !profiling::active();

    if (quiet && functionsAtWritesOnly())
    {
        const_cast<columnTime&>(*this).readModifiedObjects();

        // (a controlDict read again may have brought other function objects)
        if (functionsAtWritesOnly())
        {
            return true;
        }
    }
    return Time::run();
}


void Foam::mppic1D::columnTime::setTime
(
    const scalar newTime,
    const label newIndex
)
{
    // As Time::setTime, with the name formed here (fixed format can take
    // any number of digits: a name that does not fit is Time's)
    char buf[64];
    const int n = formatName(buf, sizeof(buf), timeToUserTime(newTime));
    if (n < 0)
    {
        Time::setTime(newTime, newIndex);
        return;
    }
    value() = newTime;
    dimensionedScalar::name().assign(buf, n);
    timeIndex_ = newIndex;
    fileHandler().setTime(*this);
}


// ************************************************************************* //
