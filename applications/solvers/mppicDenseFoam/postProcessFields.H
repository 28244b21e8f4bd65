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
    For mppicDenseFoam -postProcess: the fields the solver writes (volume
    fractions, gas state and the gas mass flux alphaRhoUf.air), read from
    the selected time, so that the function objects of -func or of
    controlDict's functions find them as during a run.

\*---------------------------------------------------------------------------*/

IOobjectList objects(mesh, runTime.timeName());

PtrList<volScalarField> volScalarFields;
ReadFields(mesh, objects, volScalarFields);

PtrList<volVectorField> volVectorFields;
ReadFields(mesh, objects, volVectorFields);

PtrList<surfaceScalarField> surfaceScalarFields;
ReadFields(mesh, objects, surfaceScalarFields);

// ************************************************************************* //
