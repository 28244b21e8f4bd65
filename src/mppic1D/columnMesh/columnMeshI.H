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

// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

inline Foam::label Foam::mppic1D::columnMesh::uniformSegment
(
    const scalar s,
    const label N
)
{
    return parcelMotion::uniformSegment(s, N);
}


inline Foam::scalar Foam::mppic1D::columnMesh::uniformWeight
(
    const scalar s,
    const label k,
    const label N
)
{
    return parcelMotion::uniformWeight(s, k, N);
}


inline Foam::label Foam::mppic1D::columnMesh::segment(const scalar x) const
{
    const label N = xc_.size();

    if (uniform_)
    {
        return uniformSegment
        (
            parcelMotion::uniformCoordinate(x, xc_[0], rdx_), N
        );
    }

    // Graded mesh: binary search for the first centre above x
    label lo = 0, hi = N;
    while (lo < hi)
    {
        const label mid = (lo + hi)/2;
        if (xc_[mid] <= x) lo = mid + 1; else hi = mid;
    }
    return lo;
}


inline Foam::scalar Foam::mppic1D::columnMesh::upperWeight
(
    const label k,
    const scalar x
) const
{
    if (uniform_)
    {
        return uniformWeight
        (
            parcelMotion::uniformCoordinate(x, xc_[0], rdx_), k, xc_.size()
        );
    }
    return wOffset_[k] + (x - wOrigin_[k])*wSlope_[k];
}


inline Foam::label Foam::mppic1D::columnMesh::cellOf(const scalar x) const
{
    if (uniform_)
    {
        const scalar s = (x - xf_[0])*rdx_;
        const label N = xc_.size();
        if (s < 0) return 0;
        const label i = label(s);
        return i < N ? i : N - 1;
    }

    label lo = 0, hi = xc_.size();
    while (lo < hi)
    {
        const label mid = (lo + hi)/2;
        if (xf_[mid + 1] <= x) lo = mid + 1; else hi = mid;
    }
    return lo < xc_.size() ? lo : xc_.size() - 1;
}


inline Foam::scalar Foam::mppic1D::columnMesh::reflected(const scalar x) const
{
    return parcelMotion::reflected(x, xf_[0], xf_[xf_.size() - 1]);
}


inline void Foam::mppic1D::columnMesh::reflect
(
    scalar& x,
    scalar& v,
    const scalar e
) const
{
    parcelMotion::reflectMoved(-e, xf_[0], xf_[xf_.size() - 1], x, v);
}


// ************************************************************************* //
