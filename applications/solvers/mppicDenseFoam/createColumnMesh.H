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
    The column mesh, read as it is also with -dry-run and -dry-run-write.
    OpenFOAM's createMesh.H swaps in a one-cell mesh for a dry run, which
    is no column; here a dry run reads the case on its own mesh, runs one
    time step (all dictionaries, submodels and parcels checked) and writes
    nothing (-dry-run) or that step's time (-dry-run-write). Function
    objects write to postProcessing-dry-run, as in OpenFOAM's dry runs.

\*---------------------------------------------------------------------------*/

const bool dryRun = args.found("dry-run") || args.found("dry-run-write");

if (dryRun)
{
    Info<< "Operating in 'dry-run' mode on the case's column mesh: the case"
        << " runs for 1 time step"
        << (args.found("dry-run-write") ? " and writes it" : ", writing"
            " nothing") << ". All checks assumed OK on a clean exit" << nl
        << endl;

    runTime.stopAt
    (
        args.found("dry-run-write") ? Time::saWriteNow : Time::saNoWriteNow
    );
    functionObject::outputPrefix = "postProcessing-dry-run";
}

Info<< "Create mesh for time = " << runTime.timeName() << nl << endl;

fvMesh mesh
(
    IOobject
    (
        fvMesh::defaultRegion,
        runTime.timeName(),
        runTime,
        IOobject::MUST_READ
    )
);

// ************************************************************************* //
