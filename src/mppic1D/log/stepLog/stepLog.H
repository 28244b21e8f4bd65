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
    Foam::mppic1D::stepLog

Description
    The opening line of each time step's log ("Time = ...", as OpenFOAM's
    solvers write it) and its closing lines, as Time::printExecutionTime
    writes them ("ExecutionTime = ... s  ClockTime = ... s"), at a fraction
    of their cost: each is one write of a logLine to the stream. A step of
    a small column takes microseconds, and printExecutionTime makes two
    system calls a step: times() for the CPU time and the write of its
    flush. Here:
      - the CPU time is read again only once a clock tick (1/100 s) of
        wall time has passed since the last reading (the steady clock
        needs no system call). times() counts in whole ticks, so the
        printed value is what it would give, up to that one tick;
      - the log is flushed at write times and once a second of wall time,
        and at a stop: FatalError exits through exit(), which flushes, and
        the signals OpenFOAM traps (and SIGTERM, SIGABRT) flush the log
        before their own handlers run. Only SIGKILL can lose a second of
        log.

SourceFiles
    stepLog.C

\*---------------------------------------------------------------------------*/

#ifndef mppic1D_stepLog_H
#define mppic1D_stepLog_H

#include "Time.H"
#include "logLine.H"
#include <chrono>

namespace Foam
{
namespace mppic1D
{

/*---------------------------------------------------------------------------*\
                           Class stepLog Declaration
\*---------------------------------------------------------------------------*/

class stepLog
{
    typedef std::chrono::steady_clock clock;

    // Private Data

        const Time& runTime_;

        //- The last reading of the CPU time, and when it was taken
        scalar cpuTime_;
        clock::time_point cpuRead_;

        //- The closing lines and the CPU and clock times they give: both
        //  change once a clock tick at most, so the lines are formed
        //  again only then
        logLine closing_;
        scalar closingCpu_;
        scalar closingClock_;

        //- When the log was last flushed
        clock::time_point flushed_;

        //- End of the last step, and the wall time and number of the
        //  steps after the first
        clock::time_point lastStep_;
        scalar stepTime_;
        label steps_;


public:

    // Static Data

        //- Size of the log's buffer when it goes to a file or a pipe [bytes]
        static const size_t bufferSize;

        //- Wall time between readings of the CPU time: a clock tick [s]
        static const scalar cpuReadInterval;

        //- Wall time between flushes of the log [s]
        static const scalar flushInterval;


    // Static Member Functions

        //- Give the log (C's stdout, which Info writes to through
        //  std::cout) a buffer of bufferSize when it goes to a file or a
        //  pipe, in place of one of st_blksize (4 kB): a small column
        //  writes 4 kB of log in about ten steps, and each such write is
        //  a system call of microseconds. A terminal keeps its line
        //  buffering. Call before anything is written to stdout
        static void bufferOutput();


    // Constructors

        //- Construct for runTime; makes the trapped signals flush the log
        explicit stepLog(const Time& runTime);


    // Member Functions

        //- Write the step's "Time = " line (and the blank line after it)
        void beginStep() const;

        //- Write the step's ExecutionTime and ClockTime lines; flush at
        //  write times and when flushInterval has passed
        void endStep();

        //- Write the mean wall time of a step of the time loop, all but
        //  the first (the time to set against the parcel and grid work)
        void report() const;
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace mppic1D
} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
