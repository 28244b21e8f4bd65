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

#include "stepLog.H"
#include <csignal>
#include <cstdio>
#include <unistd.h>

// * * * * * * * * * * * * * * * Static Data  * * * * * * * * * * * * * * * //

const size_t Foam::mppic1D::stepLog::bufferSize = 1 << 16;

const Foam::scalar Foam::mppic1D::stepLog::cpuReadInterval = 0.01;
const Foam::scalar Foam::mppic1D::stepLog::flushInterval = 1.0;


namespace
{

// The signals that flush the log, and the actions they had before
const int flushedSignals[] = {SIGINT, SIGQUIT, SIGTERM, SIGFPE, SIGSEGV, SIGABRT};
const int nFlushedSignals = sizeof(flushedSignals)/sizeof(int);
struct sigaction previousActions[nFlushedSignals];

// Flush the log (Info writes through std::cout to C's stdout), then put
// back the signal's previous action (OpenFOAM's handler, or the default)
// and raise the signal again
extern "C" void flushThenRaise(int sig)
{
    std::fflush(stdout);
    for (int i = 0; i < nFlushedSignals; ++i)
    {
        if (flushedSignals[i] == sig)
        {
            sigaction(sig, &previousActions[i], nullptr);
        }
    }
    std::raise(sig);
}

} // End anonymous namespace


// * * * * * * * * * * * * * * Static Member Functions * * * * * * * * * * * //

void Foam::mppic1D::stepLog::bufferOutput()
{
    if (!isatty(STDOUT_FILENO))
    {
        // (the buffer lives as long as the process: exit() flushes it)
        static char buffer[bufferSize];
        std::setvbuf(stdout, buffer, _IOFBF, bufferSize);
    }
}


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::mppic1D::stepLog::stepLog(const Time& runTime)
:
    runTime_(runTime),
    cpuTime_(runTime.elapsedCpuTime()),
    cpuRead_(clock::now()),
    closing_(),
    closingCpu_(-1),
    closingClock_(-1),
    flushed_(cpuRead_),
    lastStep_(cpuRead_),
    stepTime_(0),
    steps_(-1)
{
    struct sigaction flush;
    flush.sa_handler = flushThenRaise;
    sigemptyset(&flush.sa_mask);
    flush.sa_flags = 0;
    for (int i = 0; i < nFlushedSignals; ++i)
    {
        // (a signal ignored, as SIGINT in a background job, stays so)
        sigaction(flushedSignals[i], &flush, &previousActions[i]);
        if (previousActions[i].sa_handler == SIG_IGN)
        {
            sigaction(flushedSignals[i], &previousActions[i], nullptr);
        }
    }
}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

void Foam::mppic1D::stepLog::beginStep() const
{
    logLine line;
    line<< "Time = " << runTime_.timeName().c_str() << "\n\n";
    static_cast<OSstream&>(Info)<< line;
}


void Foam::mppic1D::stepLog::endStep()
{
    const clock::time_point now = clock::now();
    auto since = [now](const clock::time_point t)
    {
        return std::chrono::duration<double>(now - t).count();
    };
    if (++steps_ > 0)
    {
        stepTime_ += since(lastStep_);
    }
    lastStep_ = now;
    if (since(cpuRead_) >= cpuReadInterval)
    {
        cpuTime_ = runTime_.elapsedCpuTime();
        cpuRead_ = now;
    }

    const scalar clockTime = runTime_.elapsedClockTime();
    if (cpuTime_ != closingCpu_ || clockTime != closingClock_)
    {
        closing_.clear();
        closing_<< "ExecutionTime = " << cpuTime_ << " s  ClockTime = "
            << clockTime << " s\n\n";
        closingCpu_ = cpuTime_;
        closingClock_ = clockTime;
    }
    static_cast<OSstream&>(Info)<< closing_;

    if (runTime_.writeTime() || since(flushed_) >= flushInterval)
    {
        Info<< flush;
        flushed_ = now;
    }
}


void Foam::mppic1D::stepLog::report() const
{
    if (steps_ > 0)
    {
        Info<< "Time loop " << 1e6*stepTime_/steps_ << " us per step (wall,"
            << " over " << steps_ << " steps: all but the first)" << nl;
    }
}


// ************************************************************************* //
