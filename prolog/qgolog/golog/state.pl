:- module(qgolog_golog_state,
          [ initial_state/2,            % +Domain, -State
            state_value/3,              % +State, +Fluent, -Value
            state_pairs/2,              % +State, -Pairs
            state_update/3,             % +State0, +Pairs, -State
            state_domain/2,             % +State, -Domain
            state_values/2,             % +State, -Values
            values_state/3,             % +Domain, +Values, -State
            fluent_value_in/4,          % +Domain, +Fluent, +Values, -Value
            unknown_value/1,            % -Unknown
            open_values_updated/4       % +Domain, +Pairs, +Values0, -Values
          ]).

/** <module> States of a domain: a map fluent -> value

A state is the term `state(Domain, Values)` where Values is a flat term
`v(V1, ..., Vn, Open)`: Vi is the value of the I-th ground fluent of
Domain in standard order of fluents (the index is fixed when the domain
is loaded), and Open is an ordered list `Fluent-Value` for the instances
of *open* fluents, those declared with unbound arguments
(`prim_fluent(said(_))`), whose instances are only known when a program
or law names them.  An open instance that is not in Open has its initial
value (the first solution of initially/2 for it), computed when asked.

A fluent without a value is *unknown*: its slot holds the reserved atom
of unknown_value/1, and state_value/3 fails for it.  A fluent is unknown
when no initially/2 gives it a value, or after an action that forgets it
(forget/2), until a causal law or a sensing outcome gives it one.

States are ground and canonical: two states with the same values are `==`
and can serve as keys of a visited set (an open instance set back to its
initial value leaves Open).

The engine progresses states explicitly (qgolog_golog_progress:state_after/4);
nothing here is asserted or retracted.
*/

:- use_module(library(error)).
:- use_module(library(lists)).
:- use_module(library(apply)).
:- use_module(library(pairs)).

:- multifile prolog:message//1.

%!  unknown_value(-Unknown) is det.
%
%   The reserved value of an unknown fluent inside value vectors.

unknown_value('$golog_unknown').

%!  initial_state(+Domain:atom, -State) is det.
%
%   State is the initial state of Domain (its `initially/2` values).
%
%   @error domain_error(qgolog_golog_domain, Domain) if Domain is not loaded.

initial_state(Domain, State) :-
    must_be_domain(Domain),
    Domain:'$golog_initial'(Values),
    State = state(Domain, Values).

%!  state_value(+State, +Fluent, -Value) is nondet.
%
%   Value is the value of Fluent in State; fails if Fluent is unknown.  A
%   non-ground Fluent enumerates the ground fluents it unifies with that
%   have a value, in standard order (then the open instances).
%
%   @error qgolog(unknown_fluent(Fluent)) if a ground Fluent is not a
%   fluent of the state's domain.

state_value(state(Domain, Values), Fluent, Value) :-
    fluent_value_in(Domain, Fluent, Values, Value).

%!  fluent_value_in(+Domain, +Fluent, +Values, -Value) is nondet.
%
%   Value of Fluent in the value vector Values of Domain (the worker of
%   state_value/3, used by compiled conditions).  Fails for an unknown
%   fluent.

fluent_value_in(Domain, Fluent, Values, Value) :-
    unknown_value(U),
    (   ground(Fluent)
    ->  (   Domain:'$golog_fluent'(Fluent, I)
        ->  arg(I, Values, V0)
        ;   open_fluent(Domain, Fluent)
        ->  open_value(Domain, Fluent, Values, V0)
        ;   throw(error(qgolog(unknown_fluent(Fluent)), _))
        ),
        V0 \== U,
        Value = V0
    ;   (   Domain:'$golog_fluent'(Fluent, I),
            arg(I, Values, Value),
            Value \== U
        ;   open_fluent(Domain, Fluent),
            open_instance_value(Domain, Fluent, Values, Value),
            Value \== U
        )
    ).

open_fluent(Domain, F) :-
    Domain:'$golog_open_fluent'(P, _),
    \+ F \= P,
    !.

open_value(Domain, F, Values, V) :-
    functor(Values, _, N),
    arg(N, Values, Open),
    (   memberchk(F-V0, Open)
    ->  V = V0
    ;   open_initial_value(Domain, F, V)
    ).

%   open_initial_value(+Domain, +F, -V): the initial value of the open
%   instance F (compiled by the loader into `$golog_open_initial/2`).

open_initial_value(Domain, F, V) :-
    (   Domain:'$golog_open_initial'(F, V0)
    ->  V = V0
    ;   unknown_value(V)
    ).

%   The open instances with a value in Values: those in Open and, not
%   overridden there, those initially/2 enumerates.

open_instance_value(Domain, F, Values, V) :-
    functor(Values, _, N),
    arg(N, Values, Open),
    (   member(F-V, Open)
    ;   Domain:'$golog_open_initial'(F, V),
        ground(F),
        \+ memberchk(F-_, Open)
    ).

%!  state_pairs(+State, -Pairs:list(pair)) is det.
%
%   Pairs is `Fluent-Value` for every fluent with a value, in standard
%   order of fluents, then the open instances an action or sensing has
%   set.  Unknown fluents are left out.

state_pairs(state(Domain, Values), Pairs) :-
    Domain:'$golog_fluents'(Fluents),
    functor(Values, _, N),
    arg(N, Values, Open),
    findall(V, ( between(1, N, I), I < N, arg(I, Values, V) ), Vs),
    pairs_keys_values(Pairs0, Fluents, Vs),
    unknown_value(U),
    exclude(unknown_pair(U), Pairs0, Pairs1),
    exclude(unknown_pair(U), Open, Open1),
    append(Pairs1, Open1, Pairs).

unknown_pair(U, _-V) :-
    V == U.

%!  state_update(+State0, +Pairs:list(pair), -State) is det.
%
%   State is State0 with each `Fluent-Value` of Pairs set (e.g. a sensing
%   result).  Values must be ground.
%
%   @error qgolog(unknown_fluent(F)) for a fluent not of the domain.

state_update(state(Domain, Values0), Pairs, State) :-
    must_be(list, Pairs),
    maplist(ground_pair, Pairs),
    duplicate_term(Values0, Values1),
    open_values_updated(Domain, Pairs, Values1, Values),
    State = state(Domain, Values).

ground_pair(Pair) :-
    must_be(pair, Pair),
    Pair = F-V,
    must_be(ground, F),
    must_be(ground, V).

%!  open_values_updated(+Domain, +Pairs, +Values0, -Values) is det.
%
%   Values is the value vector Values0 with each ground `Fluent-Value` of
%   Pairs set.  Values0 must be a fresh copy: the slots of ground fluents
%   are set in place (setarg/3); open instances are put in Open.
%
%   @error qgolog(unknown_fluent(F)) for a fluent not of the domain.

open_values_updated(Domain, Pairs, Values0, Values) :-
    foldl(update_pair(Domain), Pairs, Values0-[], Values-Opens),
    (   Opens == []
    ->  true
    ;   functor(Values, _, N),
        arg(N, Values, Open0),
        foldl(open_put(Domain), Opens, Open0, Open),
        setarg(N, Values, Open)
    ).

update_pair(Domain, Fluent-Value, Values-Opens0, Values-Opens) :-
    (   Domain:'$golog_fluent'(Fluent, I)
    ->  setarg(I, Values, Value),
        Opens = Opens0
    ;   open_fluent(Domain, Fluent)
    ->  Opens = [Fluent-Value|Opens0]
    ;   throw(error(qgolog(unknown_fluent(Fluent)), _))
    ).

%   Open stays canonical: an instance at its initial value is left out.

open_put(Domain, F-V, Open0, Open) :-
    (   selectchk(F-_, Open0, Open1)
    ->  true
    ;   Open1 = Open0
    ),
    open_initial_value(Domain, F, V0),
    (   V0 == V
    ->  Open = Open1
    ;   ord_add_pair(Open1, F-V, Open)
    ).

ord_add_pair([], P, [P]).
ord_add_pair([K-V|Ps], F-W, Out) :-
    (   K @< F
    ->  Out = [K-V|Out1],
        ord_add_pair(Ps, F-W, Out1)
    ;   Out = [F-W, K-V|Ps]
    ).

%!  state_domain(+State, -Domain) is det.
%!  state_values(+State, -Values) is det.
%!  values_state(+Domain, +Values, -State) is det.
%
%   Access to the parts of a state, for the other engine modules.

state_domain(state(Domain, _), Domain).

state_values(state(_, Values), Values).

values_state(Domain, Values, state(Domain, Values)).

must_be_domain(Domain) :-
    must_be(atom, Domain),
    (   current_predicate(Domain:'$golog_initial'/1)
    ->  true
    ;   domain_error(qgolog_golog_domain, Domain)
    ).

prolog:message(error(qgolog(unknown_fluent(F)), _)) -->
    [ '~q is not a fluent of the domain.'-[F] ].
