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
    Foam::mppic1D::columnTime

Description
    OpenFOAM's Time with the time name of each step formed by
    std::to_chars instead of an ostringstream. Time::operator++ names
    every new time (Time::timeName(scalar): a std::ostringstream in the
    case's timeFormat and timePrecision), which costs about 0.4 us, a
    twentieth of a step of a small column. std::to_chars is specified as
    printf's %.*g, %.*f and %.*e, which the ostringstream's general, fixed
    and scientific formats are: the names are the same text.

    Everything else is Time's: the precision that operator++ raises at
    write times when two times would share a name, the names it forms
    there, the time directories.

    run() leaves out the function objects' call at a step that is no
    write time when each of them executes and writes at write times only
    (executeControl and writeControl writeTime, as the tutorials'
    singleGraph): Time::run calls functionObjectList::execute after every
    step, which for each function object forms two strings and profiling
    triggers and asks its controls, which say no there. At the other
    steps (the first, write times, the last, with any other function
    object, with profiling or sub-cycling) run() is Time's.

SourceFiles
    columnTime.C

\*---------------------------------------------------------------------------*/

#ifndef mppic1D_columnTime_H
#define mppic1D_columnTime_H

#include "Time.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{
namespace mppic1D
{

/*---------------------------------------------------------------------------*\
                         Class columnTime Declaration
\*---------------------------------------------------------------------------*/

class columnTime
:
    public Time
{
public:

    // Constructors

        //- Construct as Time does, from the controlDict and the arguments
        columnTime(const word& ctrlDictName, const argList& args);


    //- Destructor
    virtual ~columnTime() = default;


    // Member Functions

        //- Write the name of time t (in user time) into buf, as
        //  Time::timeName(t) forms it; return the number of characters
        static int formatName(char* buf, const int size, const scalar t);

        //- True when every function object executes and writes at write
        //  times only (executeControl and writeControl writeTime, as sets
        //  and surfaces can): none reads the fields or acts between writes
        bool functionsAtWritesOnly() const;

        //- As Time::run, without the function objects' call at a step that
        //  is no write time when they act at write times only
        virtual bool run() const;

        //- Set the time and its index; the name as Time::setTime forms it
        virtual void setTime(const scalar newTime, const label newIndex);

        //- The other forms of setTime are Time's
        using Time::setTime;
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace mppic1D
} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
