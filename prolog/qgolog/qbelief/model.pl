:- module(qgolog_qbelief_model,
          [ model_names/1,              % -Models
            model_check/1,              % +Model
            model_initial/5,            % +Model, +Scale, +Quality, +Options, -Belief
            model_degrees/4,            % +Model, +Scale, +Belief, -Pairs
            model_main/4,               % +Model, +Scale, +Belief, -Quality
            model_take/4,               % +Model, +Scale, +Belief0, -Belief
            model_put/4,                % +Model, +Scale, +Belief0, -Belief
            model_observe/6,            % +Model, +Scale, +Quality, +Noise, +Belief0, -Belief
            model_take_may_fail/2,      % +Model, +Belief
            model_take_possible/3       % +Model, +Scale, +Belief
          ]).

:- set_prolog_flag(optimise, true).     % compiled arithmetic, this file only

/** <module> Belief models behind one interface

A belief model says what a robot believes about one column, how the belief
changes when a block is taken from or put on the column or the column is
observed, and what degree each quality gets.  Every predicate takes the
model name first and dispatches to the module that implements it:

| Model         | Module               | Belief term       |
|---------------|----------------------|-------------------|
| `paper`       | qgolog_qbelief_paper        | `pb(Position, Main)` |
| `interval`    | qgolog_qbelief_interval     | `iv(Low, High, Main)` |
| `probability` | qgolog_qbelief_probability  | `pd([Count-P, ...], Main)` |

  - `paper`: the paper's triangular model (DESIGN.md): the robot reasons
    from prototypes, belief saturates at the top, it never thinks a take
    can fail (model_take_may_fail/2 is false); a take is possible when
    the main belief is not the zero quality, and model_take/4 raises
    domain_error(take_possible, B) otherwise.  It has no prior (the
    option is ignored) and no conditioning: observe(q) resets the belief
    to q's prototype.
  - `interval`: the set of counts still possible, Low..High.  With the
    option `prior(P)` the interval is the smallest one holding P's
    support (P is checked as for `probability`).
  - `probability`: an exact distribution over counts; prior uniform over
    the observed interval or `prior(Pairs)`.

For the exact models a take from a truly empty column fails and moves
nothing; degrees are the share (interval: of the possible counts;
probability: of the mass) in each quality's interval, plus a last pair
`above-D` when counts above the top of the scale are possible, so they
sum to 1; the main belief is the largest degree, ties keeping the
previous main belief when it is tied, else the lowest tied quality.
See qgolog_qbelief_interval and qgolog_qbelief_probability for the exact updates and
qgolog_qbelief_noise for the noise model of observations.

Options of model_initial/5: `prior(Pairs)`, Pairs a list `Count-Weight`
summing to exactly 1 with no weight outside the observed interval.

    ?- paper_scale(S), model_initial(interval, S, medium, [], B0),
       model_put(interval, S, B0, B1), model_degrees(interval, S, B1, Ds).
    B0 = iv(5, 8, medium), B1 = iv(6, 9, medium),
    Ds = [zero-0, small-0, medium-3r4, large-1r4].
*/

:- use_module(library(error)).
:- use_module(library(lists)).
:- use_module(library(apply)).
:- use_module(library(pairs)).
:- use_module(library(option)).
:- use_module(library(qgolog/qbelief/scale)).
:- use_module(library(qgolog/qbelief/paper)).
:- use_module(library(qgolog/qbelief/interval)).
:- use_module(library(qgolog/qbelief/probability)).
:- use_module(library(qgolog/qbelief/noise)).

:- multifile prolog:message//1.

%!  model_names(-Models:list(atom)) is det.

model_names([paper, interval, probability]).

%!  model_check(+Model) is det.
%
%   @error qgolog(unknown_model(Model, Names)) unless Model is a model name.

model_check(Model) :-
    model_names(Names),
    (   atom(Model), memberchk(Model, Names)
    ->  true
    ;   throw(error(qgolog(unknown_model(Model, Names)), _))
    ).

%!  model_initial(+Model, +Scale, +Quality, +Options, -Belief) is det.
%
%   The belief about a column observed as Quality.
%
%   @error qgolog(unknown_model(Model, Names)), qgolog(unknown_quality(Q, Names)),
%   qgolog(bad_prior(Prior, Why)).

model_initial(Model, Scale, Quality, Options, Belief) :-
    model_check(Model),
    must_be(list, Options),
    quality_bounds(Scale, Quality, _, _),
    initial_(Model, Scale, Quality, Options, Belief).

initial_(paper, Scale, Quality, _, Belief) :-
    observed_belief(Scale, Quality, Belief).
initial_(interval, Scale, Quality, Options, Belief) :-
    (   option(prior(Prior), Options)
    ->  prior_distribution(Scale, Quality, Prior, Dist),
        Dist = [Low-_|_],
        last(Dist, High-_),
        Belief = iv(Low, High, Quality)
    ;   interval_initial(Scale, Quality, Belief)
    ).
initial_(probability, Scale, Quality, Options, Belief) :-
    probability_initial(Scale, Quality, Options, Belief).

%!  model_degrees(+Model, +Scale, +Belief, -Pairs) is det.
%
%   `Quality-Degree` for every quality of Scale in order (exact
%   rationals), plus `above-D` for exact models when counts above the top
%   are possible.

model_degrees(Model, Scale, Belief, Pairs) :-
    model_check(Model),
    degrees_(Model, Scale, Belief, Pairs).

degrees_(paper, Scale, B, Pairs) :-
    belief_degrees(Scale, B, Pairs).
degrees_(interval, Scale, B, Pairs) :-
    interval_degrees(Scale, B, Pairs).
degrees_(probability, Scale, B, Pairs) :-
    probability_degrees(Scale, B, Pairs).

%!  model_main(+Model, +Scale, +Belief, -Quality) is det.
%
%   The main belief (kept in the belief term, so that ties keep the
%   previous value).

model_main(Model, _Scale, Belief, Quality) :-
    model_check(Model),
    main_(Model, Belief, Quality).

main_(paper, B, Q) :-
    belief_main(B, Q).
main_(interval, B, Q) :-
    interval_main(B, Q).
main_(probability, B, Q) :-
    probability_main(B, Q).

%!  model_take(+Model, +Scale, +Belief0, -Belief) is det.
%
%   The belief after a block is (attempted to be) taken from the column.
%
%   @error domain_error(take_possible, Belief0) for `paper` when its
%   precondition does not hold.

model_take(Model, Scale, B0, B) :-
    model_check(Model),
    take_(Model, Scale, B0, B).

take_(paper, Scale, B0, B) :-
    belief_after_take(Scale, B0, B).
take_(interval, Scale, B0, B) :-
    interval_take(Scale, B0, B).
take_(probability, Scale, B0, B) :-
    probability_take(Scale, B0, B).

%!  model_put(+Model, +Scale, +Belief0, -Belief) is det.
%
%   The belief after a block is put on the column.

model_put(Model, Scale, B0, B) :-
    model_check(Model),
    put_(Model, Scale, B0, B).

put_(paper, Scale, B0, B) :-
    belief_after_put(Scale, B0, B).
put_(interval, Scale, B0, B) :-
    interval_put(Scale, B0, B).
put_(probability, Scale, B0, B) :-
    probability_put(Scale, B0, B).

%!  model_observe(+Model, +Scale, +Quality, +Noise, +Belief0, -Belief) is det.
%
%   The belief after the column is seen as Quality, the sensor erring at
%   interval borders with probability Noise (qgolog_qbelief_noise; 0 = exact).
%
%   @error qgolog(bad_noise(Noise)) unless 0 =< Noise < 1/2.
%   @error qgolog(inconsistent_observation(Quality, Belief0)) when the
%   exact model holds Quality impossible.

model_observe(Model, Scale, Quality, Noise, B0, B) :-
    model_check(Model),
    noise_value(Noise, E),
    quality_bounds(Scale, Quality, _, _),
    observe_(Model, Scale, Quality, E, B0, B).

observe_(paper, Scale, Quality, _, _, B) :-
    observed_belief(Scale, Quality, B).
observe_(interval, Scale, Quality, E, B0, B) :-
    interval_observe(Scale, Quality, E, B0, B).
observe_(probability, Scale, Quality, E, B0, B) :-
    probability_observe(Scale, Quality, E, B0, B).

%!  model_take_may_fail(+Model, +Belief) is semidet.
%
%   Under Model a take from the column may find it empty.  Never for
%   `paper` (its robot does not know failure).

model_take_may_fail(Model, Belief) :-
    model_check(Model),
    may_fail_(Model, Belief).

may_fail_(paper, _) :-
    fail.
may_fail_(interval, B) :-
    interval_take_may_fail(B).
may_fail_(probability, B) :-
    probability_take_may_fail(B).

%!  model_take_possible(+Model, +Scale, +Belief) is semidet.
%
%   The precondition of a take under Model: `paper`, the main belief is
%   not the zero quality; exact models, the take is not certain to fail.

model_take_possible(Model, Scale, Belief) :-
    model_check(Model),
    possible_(Model, Scale, Belief).

possible_(paper, Scale, B) :-
    take_possible(Scale, B).
possible_(interval, _, B) :-
    interval_take_possible(B).
possible_(probability, _, B) :-
    probability_take_possible(B).

prolog:message(error(qgolog(unknown_model(Model, Names)), _)) -->
    { atomic_list_concat(Names, ', ', List) },
    [ 'Unknown belief model ~q (the models are: ~w).'-[Model, List] ].
