:- module(qgolog_golog_progress,
          [ action_possible/3,          % +Domain, ?Action, +State
            state_after/4,              % +Domain, +Action, +State0, -State
            state_sensed/5,             % +Domain, +Action, +Outcome, +State0, -State
            action_id/3,                % +Domain, ?Action, -Id
            values_possible/3,          % +Domain, +Id, +Values
            values_after/5              % +Domain, +Action, +Id, +Values0, -Values
          ]).

/** <module> Progression of states by actions

`state_after/4` applies a primitive (or exogenous) action: every causal
law of the action is evaluated in the state *before* the action and all
effects are applied together; fluents no law touches keep their value
(the frame rule), except those the action forgets (forget/2), which
become unknown.  Two laws giving one fluent different values is an error
naming both.  Preconditions are checked separately by action_possible/3;
an action without any poss/2 is never possible (as in IndiGolog).

`state_sensed/5` applies the outcome of a sensing action, as IndiGolog's
sensing: senses(A, F) sets F to the outcome, senses(A, Outcome, F, V,
Cond) sets F to V when Cond holds.

The laws and preconditions of an action are compiled the first time the
action is used (qgolog_golog_laws), so this module runs the compiled
clauses `$golog_poss/2` and `$golog_effects/3` of the domain module.
*/

:- use_module(library(error)).
:- use_module(library(lists)).
:- use_module(library(apply)).
:- use_module(library(pairs)).
:- use_module(library(qgolog/golog/state)).
:- use_module(library(qgolog/golog/eval)).
:- use_module(library(qgolog/golog/laws)).

:- multifile prolog:message//1.

%!  action_possible(+Domain, ?Action, +State) is nondet.
%
%   Action is a ground action of Domain whose precondition holds in
%   State.  A partial Action enumerates the matching primitive actions
%   in declaration order.
%
%   @error qgolog(undeclared_action(A)) if a ground Action is not an action.

action_possible(Domain, Action, State) :-
    state_values(State, Values),
    action_id(Domain, Action, Id),
    values_possible(Domain, Id, Values).

%!  action_id(+Domain, ?Action, -Id) is nondet.
%
%   Id is the number of the ground action Action (given on first use).
%   A partial Action enumerates the matching primitive actions.
%
%   @error qgolog(undeclared_action(A)) if a ground Action is not an action.

action_id(Domain, Action, Id) :-
    (   ground(Action)
    ->  action_compiled(Domain, Action, Id)
    ;   pattern_action_id(Domain, Action, Id)
    ).

%!  values_possible(+Domain, +Id, +Values) is semidet.
%
%   The precondition of action number Id holds for value vector Values.

values_possible(Domain, Id, Values) :-
    Domain:'$golog_poss'(Id, Values),
    !.

%!  state_after(+Domain, +Action, +State0, -State) is det.
%
%   State results from doing the ground Action in State0 (no poss check).
%
%   @error qgolog(conflicting_effects(A, F, V1, Src1, V2, Src2)) if two
%   laws give fluent F two different values.

state_after(Domain, Action, State0, State) :-
    must_be(ground, Action),
    state_values(State0, Values0),
    action_id(Domain, Action, Id),
    values_after(Domain, Action, Id, Values0, Values),
    values_state(Domain, Values, State).

%!  values_after(+Domain, +Action, +Id, +Values0, -Values) is det.
%
%   Worker of state_after/4 on value vectors.

values_after(Domain, Action, Id, Values0, Values) :-
    Domain:'$golog_effects'(Id, Values0, Effects0),
    !,
    (   Effects0 == []
    ->  Values = Values0
    ;   merge_effects(Effects0, Domain, Action, Effects1, Forgets),
        forgotten(Forgets, Effects1, Effects),
        duplicate_term(Values0, Values1),
        set_effects(Effects, Values1, Opens),
        (   Opens == []
        ->  Values = Values1
        ;   open_values_updated(Domain, Opens, Values1, Values)
        )
    ).

merge_effects([], _, _, [], []).
merge_effects([E|Es0], M, A, Es, Ks) :-
    merge_effect(E, Es0, M, A, Es, Ks).

merge_effect(forget(Ks), _, _, _, [], Ks).
merge_effect(K-(V-Src), Es0, M, A, [K-V|Es], Ks) :-
    (   ground(V)
    ->  true
    ;   key_fluent(M, K, F),
        throw(error(qgolog(nonground_effect(A, F, V, Src)), _))
    ),
    same_fluent(Es0, K, V, Src, M, A, Es1),
    merge_effects(Es1, M, A, Es, Ks).

same_fluent([K-(V2-Src2)|Es0], K, V, Src, M, A, Es) :-
    !,
    (   same_value(V, V2)
    ->  same_fluent(Es0, K, V, Src, M, A, Es)
    ;   key_fluent(M, K, F),
        throw(error(qgolog(conflicting_effects(A, F, V, Src, V2, Src2)), _))
    ).
same_fluent(Es, _, _, _, _, _, Es).

key_fluent(M, K, F) :-
    (   integer(K)
    ->  M:'$golog_fluents'(Fs),
        nth1(K, Fs, F)
    ;   K = open(F)
    ).

same_value(V1, V2) :-
    (   V1 == V2
    ->  true
    ;   number(V1),
        number(V2),
        V1 =:= V2
    ).

%   A forgotten fluent becomes unknown unless a law of the action sets it.

forgotten([], Effects, Effects).
forgotten([K|Ks], Effects0, Effects) :-
    (   memberchk(K-_, Effects0)
    ->  Effects1 = Effects0
    ;   unknown_value(U),
        Effects1 = [K-U|Effects0]
    ),
    forgotten(Ks, Effects1, Effects).

set_effects([], _, []).
set_effects([K-V|Es], Values, Opens) :-
    (   integer(K)
    ->  setarg(K, Values, V),
        Opens = Opens1
    ;   K = open(F),
        Opens = [F-V|Opens1]
    ),
    set_effects(Es, Values, Opens1).

%!  state_sensed(+Domain, +Action, +Outcome, +State0, -State) is det.
%
%   State is State0, the state right after the sensing Action, with the
%   sensing Outcome applied as IndiGolog applies it: every fluent F of a
%   senses(Action, F) gets the value Outcome, every F of a
%   senses(Action, Outcome, F, V, Cond) whose Cond holds in State0 gets
%   V (for each fluent, the first such declaration that applies).  An
%   action that senses nothing leaves the state as it is.
%
%   @error instantiation_error if Action or Outcome is not ground.

state_sensed(Domain, Action, Outcome, State0, State) :-
    must_be(ground, Action),
    must_be(ground, Outcome),
    findall(F-V, sensed_pair(Domain, Action, Outcome, State0, F, V), Pairs0),
    first_per_fluent(Pairs0, Pairs),
    (   Pairs == []
    ->  State = State0
    ;   state_update(State0, Pairs, State)
    ).

sensed_pair(M, A, Outcome, _, F, Outcome) :-
    bounded_call(M, senses(A, F)),
    must_be_sensed_fluent(A, F).
sensed_pair(M, A, Outcome, S0, F, V) :-
    bounded_call(M, senses(A, Outcome, F, V, Cond)),
    holds(M, Cond, S0),
    must_be_sensed_fluent(A, F),
    (   ground(V)
    ->  true
    ;   throw(error(qgolog(nonground_sensed(A, F, V)), _))
    ).

must_be_sensed_fluent(A, F) :-
    (   ground(F)
    ->  true
    ;   throw(error(qgolog(nonground_sensed(A, F, F)), _))
    ).

first_per_fluent([], []).
first_per_fluent([F-V|Ps0], [F-V|Ps]) :-
    exclude(same_key(F), Ps0, Ps1),
    first_per_fluent(Ps1, Ps).

same_key(F, G-_) :-
    F == G.

prolog:message(error(qgolog(conflicting_effects(A, F, V1, Src1, V2, Src2)), _)) -->
    [ 'Action ~q gives fluent ~q two values: ~q by the law at ~w and ~q by the law at ~w.'-
      [A, F, V1, Where1, V2, Where2] ],
    { src_text(Src1, Where1), src_text(Src2, Where2) }.
prolog:message(error(qgolog(nonground_effect(A, F, V0, Src)), _)) -->
    { copy_term(V0, V),
      numbervars(V, 0, _, [singletons(true)]),
      src_text(Src, Where) },
    [ 'The law at ~w gives fluent ~q the unbound value ~p for action ~q.'-[Where, F, V, A] ].
prolog:message(error(qgolog(nonground_sensed(A, F, V)), _)) -->
    [ 'Sensing with ~q gives ~p the unbound value ~p.'-[A, F, V] ].
prolog:message(error(qgolog(undeclared_action(A)), _)) -->
    [ '~p is not a declared primitive action.'-[A] ].

src_text(src(clauses(Name), I), Text) :- !,
    format(atom(Text), 'clause ~w of domain ~w', [I, Name]).
src_text(src(File, Line), Text) :-
    format(atom(Text), '~w:~w', [File, Line]).
