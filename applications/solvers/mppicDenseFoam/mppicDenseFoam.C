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

Application
    mppicDenseFoam

Group
    grpLagrangianSolvers

Description
    Transient solver for dense particulate flows in a 1D column by the
    multiphase particle-in-cell (MP-PIC) method of Andrews & O'Rourke
    (1996): a compressible gas on the column grid and parcels of particles
    of any number of species, coupled by drag, gas pressure and a solids
    stress, advanced by the paper's implicit scheme.

    The model is mppic1D::mppicColumn (src/mppic1D); this driver only
    loops over time.

    Options as OpenFOAM's solvers have them: -parallel, -postProcess (the
    function objects of -func or controlDict on written times), -dry-run
    and -dry-run-write (one time step on the case's own column mesh).

\*---------------------------------------------------------------------------*/

#include "fvCFD.H"
#include "mppicColumn.H"
#include "columnTime.H"
#include "numberFormat.H"
#include "stepLog.H"
#include "ReadFields.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

int main(int argc, char *argv[])
{
    // The log's buffer, before anything is written to it
    mppic1D::stepLog::bufferOutput();

    argList::addNote
    (
        "Transient 1D MP-PIC solver for dense particulate flows"
        " (Andrews & O'Rourke 1996)"
    );

    // Every file's numbers by std::to_chars (the same text as printf's)
    mppic1D::numberFormat::install();

    // -postProcess: the function objects on written times, then exit
    #define NO_CONTROL
    #define CREATE_MESH createColumnMesh.H
    #define CREATE_FIELDS postProcessFields.H
    #include "postProcess.H"

    #include "addCheckCaseOptions.H"
    #include "setRootCaseLists.H"

    // createTime.H with Time's step names formed without an ostringstream
    Info<< "Create time\n" << endl;
    mppic1D::columnTime runTime(Time::controlDictName, args);

    #include "createColumnMesh.H"

    // Fields are written with writePrecision; the log needs fewer digits
    Sout.precision(6);

    mppic1D::mppicColumn column(mesh);

    // The initial state comes from constant/ dictionaries: write it as the
    // start time, so that post-processing and restarts see it
    if (!column.restarted() && !args.found("dry-run"))
    {
        column.write();
        runTime.writeNow();
    }

    Info<< "\nStarting time loop\n" << endl;

    // Each step's Time and ExecutionTime lines; the log is flushed at
    // write times and once a second (stepLog)
    mppic1D::stepLog log(runTime);

    // The output fields (alpha, p, U, rho of the gas) are formed at write
    // times, and after every step when a function object may read them
    // then (probes, or any that executes each step). The function objects
    // are read at the first runTime.loop()
    bool fieldsEachStep = true;

    while (runTime.loop())
    {
        if (runTime.timeIndex() == runTime.startTimeIndex() + 1)
        {
            fieldsEachStep = !runTime.functionsAtWritesOnly();
        }

        log.beginStep();

        column.evolve();
        if (fieldsEachStep || runTime.writeTime())
        {
            column.updateFields();
        }
        if (runTime.writeTime())
        {
            column.write();
        }

        runTime.write();

        log.endStep();
    }

    column.reportTiming();
    log.report();

    Info<< "End\n" << endl;

    return 0;
}


// ************************************************************************* //
