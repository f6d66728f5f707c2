:- module(qgolog_qbelief_noise,
          [ noise_value/2,              % +Noise, -E
            seen_distribution/4,        % +Scale, +E, +Count, -Pairs
            seen_likelihood/5,          % +Scale, +E, +Count, +Quality, -P
            seen_quality_sample/5,      % +Scale, +E, +Count, +U, -Quality
            noisy_observation/4,        % +Scale, +E, +Count, -Quality
            noisy_observations/4        % +Scale, +E, +Counts, -Qualities
          ]).

:- set_prolog_flag(optimise, true).     % compiled arithmetic, this file only

/** <module> Observation noise near interval borders

The robot sees a column of Count blocks as a quality of the scale.  With
noise E (a number, 0 =< E < 1/2) it errs only at the borders of intervals:

  - a count that is the *lowest* count of its quality's interval, when a
    lower quality exists, is seen as that lower quality with probability E;
  - a count that is the *highest* count of its quality's interval, when a
    higher quality exists, is seen as that higher quality with probability E;
  - otherwise (and with the remaining probability) it is seen correctly.

A one-count interval in the middle of a scale is both lowest and highest,
so it is seen as each neighbour with probability E and correctly with
1 - 2E; this is why E must stay below 1/2.  A count above the top of the
scale is seen as the top quality, always (the sensor saturates).  With
E = 0 every observation is correct.

All probabilities are exact rationals: a float noise is turned into a
rational with rationalize/1 (0.1 becomes 1r10).

Sampling is reproducible: seen_quality_sample/5 takes the uniform number U
in [0,1) itself; noisy_observation/4 draws U from library(random), so a
caller that runs set_random(seed(S)) first gets the same observations for
the same S.

    ?- paper_scale(S), seen_distribution(S, 1r10, 5, Ps).
    Ps = [small-1r10, medium-9r10].
    ?- paper_scale(S), seen_distribution(S, 1r10, 6, Ps).
    Ps = [medium-1].
*/

:- use_module(library(error)).
:- use_module(library(lists)).
:- use_module(library(apply)).
:- use_module(library(yall)).           % lambdas compiled, not copied per call
:- use_module(library(random)).
:- use_module(library(qgolog/qbelief/scale)).

:- multifile prolog:message//1.

%!  noise_value(+Noise, -E) is det.
%
%   E is Noise as an exact rational (floats via rationalize/1).
%
%   @error qgolog(bad_noise(Noise)) unless Noise is a number in [0, 1/2).

noise_value(Noise, E) :-
    (   number(Noise)
    ->  (   float(Noise)
        ->  E0 is rationalize(Noise)
        ;   E0 = Noise
        ),
        (   E0 >= 0, E0 < 1r2
        ->  E = E0
        ;   throw(error(qgolog(bad_noise(Noise)), _))
        )
    ;   throw(error(qgolog(bad_noise(Noise)), _))
    ).

%!  seen_distribution(+Scale, +E, +Count:nonneg, -Pairs) is det.
%
%   Pairs is `Quality-Probability` for every quality seen with positive
%   probability from a column of Count blocks, in scale order.
%
%   @error qgolog(bad_noise(E)) for a bad noise value.

seen_distribution(Scale, Noise, Count, Pairs) :-
    noise_value(Noise, E),
    must_be(nonneg, Count),
    seen_distribution_(Scale, E, Count, Pairs).

seen_distribution_(Scale, E, Count, Pairs) :-
    Qs = Scale.qualities,
    scale_top_count(Scale, Top),
    (   Count > Top
    ->  last(Qs, q(TopQ, _, _)),
        Pairs = [TopQ-1]
    ;   nth0(K, Qs, q(Q, Low, High)),
        Count >= Low,
        Count =< High
    ->  (   Count =:= Low, K > 0
        ->  K0 is K - 1,
            nth0(K0, Qs, q(Below, _, _)),
            Down = [Below-E]
        ;   Down = []
        ),
        (   Count =:= High, K1 is K + 1, nth0(K1, Qs, q(Above, _, _))
        ->  Up = [Above-E]
        ;   Up = []
        ),
        sum_pairs_values(Down, PD),
        sum_pairs_values(Up, PU),
        PC is 1 - PD - PU,
        append([Down, [Q-PC], Up], Pairs0),
        exclude(zero_pair, Pairs0, Pairs)
    ).

sum_pairs_values(Pairs, Sum) :-
    foldl([_-P, S0, S]>>(S is S0 + P), Pairs, 0, Sum).

zero_pair(_-P) :-
    P =:= 0.

%!  seen_likelihood(+Scale, +E, +Count:nonneg, +Quality, -P) is det.
%
%   P is the probability of seeing Quality from a column of Count blocks.

seen_likelihood(Scale, Noise, Count, Quality, P) :-
    seen_distribution(Scale, Noise, Count, Pairs),
    (   memberchk(Quality-P0, Pairs)
    ->  P = P0
    ;   P = 0
    ).

%!  seen_quality_sample(+Scale, +E, +Count:nonneg, +U, -Quality) is det.
%
%   Quality is what is seen from Count blocks when the uniform random
%   number U (0 =< U < 1) is drawn: the first quality, in scale order,
%   whose cumulative probability exceeds U.

seen_quality_sample(Scale, Noise, Count, U, Quality) :-
    must_be(number, U),
    seen_distribution(Scale, Noise, Count, Pairs),
    pick_cumulative(Pairs, U, 0, Quality).

pick_cumulative([Q-P|Rest], U, C0, Quality) :-
    C is C0 + P,
    (   ( U < C ; Rest == [] )
    ->  Quality = Q
    ;   pick_cumulative(Rest, U, C, Quality)
    ).

%!  noisy_observation(+Scale, +E, +Count:nonneg, -Quality) is det.
%
%   Quality is seen from Count blocks, with U drawn by random_float/0 of
%   library(random): seed it with set_random(seed(S)) to reproduce a run.

noisy_observation(Scale, Noise, Count, Quality) :-
    U is random_float,
    seen_quality_sample(Scale, Noise, Count, U, Quality).

%!  noisy_observations(+Scale, +E, +Counts:list(nonneg), -Qualities) is det.
%
%   noisy_observation/4 for each column, left to right.

noisy_observations(Scale, Noise, Counts, Qualities) :-
    must_be(list(nonneg), Counts),
    maplist(noisy_observation(Scale, Noise), Counts, Qualities).

prolog:message(error(qgolog(bad_noise(Noise)), _)) -->
    [ 'Bad observation noise ~q: it must be a number at least 0 and below 0.5.'-[Noise] ].
