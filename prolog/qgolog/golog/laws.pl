:- module(qgolog_golog_laws,
          [ action_compiled/3,          % +Domain, +Action, -Id
            domain_action_declared/2,   % +Domain, +Action
            pattern_action/2,           % +Domain, ?Action
            pattern_actions/3,          % +Domain, +Pattern, -Actions
            pattern_action_id/3         % +Domain, ?Action, -Id
          ]).

/** <module> Preconditions and causal laws, compiled per action on first use

Nothing is grounded when a domain is loaded: a domain may declare
hundreds of thousands of ground actions (`prim_action(play(C, D)) :-
card(C), card(D)`).  The first time a ground action is used (its
precondition tested or its effects applied), its declaration is checked,
it gets a number, and its preconditions and causal laws are compiled
into clauses of the domain module:

    '$golog_action'(Action, Id)
    '$golog_poss'(Id, Values) :- Cond1.        % one clause per poss/2
    '$golog_effects'(Id, Values, Effects) :- Body.

These are caches of compiled code (like `$golog_cond/3`), not world or
search state; compiling is done under a mutex, so threads may share a
domain.  Actions declared with unbound arguments (`prim_action(say(_))`)
are instantiated when a program names them: any ground instance that
unifies with the declaration is an action.
*/

:- use_module(library(error)).
:- use_module(library(lists)).
:- use_module(library(apply)).
:- use_module(library(pairs)).
:- use_module(library(solution_sequences), [distinct/2, limit/2]).
:- use_module(library(qgolog/golog/eval)).
:- use_module(library(qgolog/golog/state)).

:- multifile prolog:message//1.

%!  action_compiled(+Domain, +Action, -Id) is det.
%
%   Id is the number of the ground Action (a primitive or exogenous
%   action of Domain), whose laws are compiled.
%
%   @error qgolog(undeclared_action(A)) if Action is no action of Domain;
%   qgolog(at(Src, What)) for a law or precondition that cannot be
%   compiled for Action.

action_compiled(M, A, Id) :-
    (   M:'$golog_action'(A, Id0)
    ->  Id = Id0
    ;   with_mutex(golog_action_compile, new_action(M, A, Id))
    ).

new_action(M, A, Id) :-
    (   M:'$golog_action'(A, Id0)
    ->  Id = Id0
    ;   domain_action_declared(M, A)
    ->  (   retract(M:'$golog_next_action'(Id0))
        ->  Id = Id0
        ;   Id = 1
        ),
        Id1 is Id + 1,
        assertz(M:'$golog_next_action'(Id1)),
        compile_action(M, A, Id),
        assertz(M:'$golog_action'(A, Id))
    ;   throw(error(qgolog(undeclared_action(A)), _))
    ).

%!  domain_action_declared(+Domain, +Action) is semidet.
%
%   The ground Action is declared by prim_action/1 or exog_action/1.

domain_action_declared(M, A) :-
    (   once(bounded_call(M, prim_action(A)))
    ->  true
    ;   once(bounded_call(M, exog_action(A)))
    ).

%!  pattern_action(+Domain, ?Action) is nondet.
%
%   Action is a ground primitive action of Domain, in the order
%   prim_action/1 gives them, without repetitions.  Instances left
%   non-ground by the declaration (prim_action(say(_))) are not
%   enumerated: a program must name their arguments.  For a pattern with
%   at most 20,000 actions the list is kept (per variant of the pattern);
%   a larger one is enumerated anew each time, one action at a time, so
%   that nothing grounds all the actions of a big domain at once (at most
%   the Prolog flag `qgolog_max_actions` of them, default 1,000,000: a
%   declaration with infinitely many solutions is stopped).
%   Counting a pattern may take at most the inferences of the flag
%   `qgolog_eval_inferences` (a declaration with infinitely many
%   solutions is stopped, naming prim_action/1).

pattern_action(M, P) :-
    pattern_key(P, K),
    (   M:'$golog_pattern'(K, As)
    ->  member(P, As)
    ;   M:'$golog_pattern_large'(K)
    ->  streamed_action(M, P)
    ;   counted_pattern(M, P, K),
        pattern_action(M, P)
    ).

pattern_key(P, K) :-
    copy_term(P, K),
    numbervars(K, 0, _).

streamed_action(M, P) :-
    copy_term(P, P0),
    current_prolog_flag(qgolog_max_actions, Max),
    Count = count(0),
    distinct(P, ( bounded_call(M, prim_action(P)),
                  ground(P) )),
    arg(1, Count, N0),
    N is N0 + 1,
    nb_setarg(1, Count, N),
    (   N > Max
    ->  throw(error(qgolog(too_many_actions(P0, Max)), _))
    ;   true
    ).

:- create_prolog_flag(qgolog_max_actions, 1_000_000,
                      [type(integer), keep(true)]).

pattern_cache_limit(20_000).

counted_pattern(M, P, K) :-
    pattern_cache_limit(Cap),
    Cap1 is Cap + 1,
    current_prolog_flag(qgolog_eval_inferences, Limit),
    call_with_inference_limit(
        findall(P, limit(Cap1, streamed_action(M, P)), As),
        Limit, R),
    (   R == inference_limit_exceeded
    ->  copy_term(P, P1),
        throw(error(qgolog(eval_exhausted(prim_action(P1), Limit)), _))
    ;   true
    ),
    length(As, N),
    with_mutex(golog_action_compile,
               (   (   M:'$golog_pattern'(K, _)
                   ;   M:'$golog_pattern_large'(K)
                   )
               ->  true
               ;   N =< Cap
               ->  assertz(M:'$golog_pattern'(K, As))
               ;   assertz(M:'$golog_pattern_large'(K))
               )).

%!  pattern_actions(+Domain, +Pattern, -Actions:list) is det.
%
%   Actions are all the solutions of pattern_action/2 for Pattern.

pattern_actions(M, P, As) :-
    findall(P, pattern_action(M, P), As).

%!  pattern_action_id(+Domain, ?Action, -Id) is nondet.
%
%   Action is as for pattern_action/2, with its number Id (compiled).  For
%   a pattern whose list is kept, the numbered list is kept too (the form
%   the interpreter enumerates for pi(A, A)).

pattern_action_id(M, P, Id) :-
    pattern_key(P, K),
    (   M:'$golog_pattern_ids'(K, Pairs)
    ->  member(P-Id, Pairs)
    ;   M:'$golog_pattern'(K, As)
    ->  findall(A-I, ( member(A, As), action_compiled(M, A, I) ), Pairs),
        with_mutex(golog_action_compile,
                   (   M:'$golog_pattern_ids'(K, _)
                   ->  true
                   ;   assertz(M:'$golog_pattern_ids'(K, Pairs))
                   )),
        member(P-Id, Pairs)
    ;   M:'$golog_pattern_large'(K)
    ->  streamed_action(M, P),
        action_compiled(M, P, Id)
    ;   counted_pattern(M, P, K),
        pattern_action_id(M, P, Id)
    ).

                 /*******************************
                 *        COMPILE ACTION        *
                 *******************************/

compile_action(M, A, Id) :-
    poss_instances(M, A, Poss),
    forall(member(Src-C, Poss),
           in_src(Src, compile_poss(M, Id, C))),
    law_instances(M, A, Laws0),
    shared_atoms(Laws0, Atoms),
    maplist(atom_flag_step(M, Vals, Laws0), Atoms, Flags, Pre),
    maplist(flagged_law(Atoms-Flags), Laws0, Laws),
    maplist(compile_law(M, Vals), Laws, Steps0),
    append(Pre, Steps0, Steps),
    forget_keys(M, A, Keys),
    (   Keys == []
    ->  Tail = []
    ;   Tail = [forget(Keys)]
    ),
    effects_body(Steps, Tail, Effects, Body0),
    local_goal(M, Body0, Body),
    assertz(M:('$golog_effects'(Id, Vals, Effects) :- Body)).

poss_instances(M, A, Poss) :-
    findall(Src-C,
            ( clause(M:poss(A, C), B, Ref),
              M:'$golog_src'(Ref, Src),
              in_src(Src, bounded_call(M, B))
            ),
            Poss).

compile_poss(M, Id, C) :-
    condition_goal(M, C, Vals, G0),
    local_goal(M, G0, G),
    assertz(M:('$golog_poss'(Id, Vals) :- G)).

%   law_instances(+M, +A, -Laws): law(Key, Src, V, C) for every instance
%   of a causal law of A, sorted by fluent key (index, then open(F)) and
%   then file order, so effects come out sorted and merging needs no sort.

law_instances(M, A, Laws) :-
    findall(Key-(Pos-law(Key, Src, V, C)),
            ( law_clause(M, A, F0, V0, C0, Src),
              src_position(Src, Pos),
              law_instance(M, Src, F0, V0, C0, Key, V, C)
            ),
            Keyed),
    msort(Keyed, Sorted),
    pairs_values(Sorted, Pairs),
    pairs_values(Pairs, Laws).

law_clause(M, A, F, V, C, Src) :-
    law_head(A, F, V, C, Head),
    clause(M:Head, B, Ref),
    M:'$golog_src'(Ref, Src),
    in_src(Src, bounded_call(M, B)).

law_head(A, F, V, C, causes_val(A, F, V, C)).
law_head(A, F, V, C, causal_val(A, F, V, C)).
law_head(A, F, true, C, causes_true(A, F, C)).
law_head(A, F, false, C, causes_false(A, F, C)).

src_position(src(_, Pos), Pos).

law_instance(M, Src, F0, V0, C0, Key, V, C) :-
    (   ground(F0)
    ->  (   M:'$golog_fluent'(F0, I)
        ->  Key = I
        ;   open_family(M, F0)
        ->  Key = open(F0)
        ;   at(Src, undeclared_fluent(F0))
        ),
        V = V0,
        C = C0
    ;   open_family(M, F0)
    ->  at(Src, open_law(F0))
    ;   copy_term(F0-V0-C0, F-V-C),
        M:'$golog_fluent'(F, Key)
    ).

open_family(M, F) :-
    M:'$golog_open_fluent'(P, _),
    \+ F \= P,
    !.

compile_law(M, Vals, law(Key, Src, V, C0), step(G, Key-(V-Src))) :-
    tests_first(C0, C),
    in_src(Src, condition_goal(M, C, Vals, G)).

%   Laws of one action often test the same things (the moving-blocks laws
%   come in threes under one guard, and the guards test large(X) > 0.0
%   both ways): a ground comparison that occurs twice or more in the
%   laws of the action, and is the first test of one of them, is
%   evaluated once, at the start of the effects clause, into a flag.
%   Conditions are pure, so this changes no result.

shared_atoms(Laws, Shared) :-
    findall(At,
            ( member(law(_, _, _, C), Laws),
              cond_atom(C, At)
            ),
            All),
    msort(All, Sorted),
    clumped_pairs(Sorted, Counts),
    findall(At, ( member(At-N, Counts),
                  N >= 2,
                  first_test(Laws, At)
                ),
            Shared).

%   first_test(+Laws, +Atom): Atom is the first test of some law, so it
%   is evaluated whenever the action is (evaluating it first for all the
%   laws raises no error the laws would not raise themselves).

first_test(Laws, At) :-
    member(law(_, _, _, C), Laws),
    law_parts(C, [T|_], _),
    T == At,
    !.

%   cond_atom(+C, -Atom): a ground comparison of C outside quantifiers.

cond_atom(C, _) :-
    var(C),
    !,
    fail.
cond_atom(C, At) :-
    connective_parts(C, Parts),
    !,
    member(P, Parts),
    cond_atom(P, At).
cond_atom(C, C) :-
    comparison_atom(C),
    ground(C).

connective_parts(and(A, B), [A, B]).
connective_parts((A, B), [A, B]).
connective_parts(or(A, B), [A, B]).
connective_parts((A ; B), [A, B]).
connective_parts(impl(A, B), [A, B]).
connective_parts(equiv(A, B), [A, B]).
connective_parts(neg(A), [A]).
connective_parts(not(A), [A]).
connective_parts(\+ A, [A]).

comparison_atom(_ < _).
comparison_atom(_ > _).
comparison_atom(_ =< _).
comparison_atom(_ >= _).
comparison_atom(_ =:= _).
comparison_atom(_ =\= _).
comparison_atom(_ = _).
comparison_atom(_ \= _).
comparison_atom(_ == _).
comparison_atom(_ \== _).

clumped_pairs([], []).
clumped_pairs([T|Ts], [T-N|Ps]) :-
    same_prefix(Ts, T, 1, N, Rest),
    clumped_pairs(Rest, Ps).

same_prefix([T1|Ts], T, N0, N, Rest) :-
    T1 == T,
    !,
    N1 is N0 + 1,
    same_prefix(Ts, T, N1, N, Rest).
same_prefix(Rest, _, N, N, Rest).

atom_flag_step(M, Vals, Laws, At, Flag, step(Pre, none)) :-
    once(( member(law(_, Src, _, C), Laws),
           cond_atom(C, At0),
           At0 == At )),
    in_src(Src, condition_goal(M, At, Vals, GA)),
    Pre = (   GA
          ->  Flag = true
          ;   Flag = false
          ).

%   flagged_law(+Atoms-Flags, +Law0, -Law): the shared comparisons of
%   Law0's condition replaced by '$golog_flag'(Flag, Atom).

flagged_law(AF, law(Key, Src, V, C0), law(Key, Src, V, C)) :-
    flagged(C0, AF, C).

flagged(C, _, C) :-
    var(C),
    !.
flagged(C0, AF, C) :-
    connective_parts(C0, Parts0),
    !,
    flagged_parts(Parts0, AF, Parts),
    C0 =.. [Op|_],
    C =.. [Op|Parts].
flagged(C0, Atoms-Flags, C) :-
    flagged_atom(C0, Atoms, Flags, C).

flagged_parts([], _, []).
flagged_parts([P0|Ps0], AF, [P|Ps]) :-
    flagged(P0, AF, P),
    flagged_parts(Ps0, AF, Ps).

flagged_atom(C0, Atoms, Flags, C) :-
    (   comparison_atom(C0),
        ground(C0),
        nth1(I, Atoms, At),
        At == C0
    ->  nth1(I, Flags, F),
        C = '$golog_flag'(F, C0)
    ;   C = C0
    ).

%   law_parts(+C, -Tests, -Values): the conjuncts of C split as
%   tests_first/2 orders them.

law_parts(C, Tests, Values) :-
    conjuncts(C, Cs),
    partition(value_conjunct(Cs), Cs, Values, Tests).

%   tests_first(+C0, -C): a law's condition with the conjuncts that only
%   compute a value (`N is large(X) - 0.25`, whose N nothing else uses)
%   moved after the tests, so the value is computed only when the law
%   fires.  Conditions are pure, so the meaning is the same.

tests_first(C0, C) :-
    conjuncts(C0, Cs),
    partition(value_conjunct(Cs), Cs, Values, Tests0),
    partition(is_flag, Tests0, Flagged, Tests1),
    append(Flagged, Tests1, Tests),
    (   Tests == []
    ->  C = C0
    ;   append(Tests, Values, All),
        conjunction(All, C)
    ).

is_flag(C) :-
    nonvar(C),
    C = '$golog_flag'(_, _).

conjuncts(C, Cs) :-
    (   nonvar(C),
        ( C = and(A, B) ; C = (A, B) )
    ->  conjuncts(A, As),
        conjuncts(B, Bs),
        append(As, Bs, Cs)
    ;   Cs = [C]
    ).

value_conjunct(Cs, C) :-
    nonvar(C),
    C = (X is _),
    var(X),
    forall(( member(C1, Cs), C1 \== C ),
           \+ occurs_var(X, C1)).

occurs_var(X, T) :-
    term_variables(T, Vs),
    member(V, Vs),
    V == X,
    !.

conjunction([C], C) :- !.
conjunction([C|Cs], and(C, C1)) :-
    conjunction(Cs, C1).

%   All laws of one ground action become one clause
%
%       '$golog_effects'(Id, Vals, Effects) :-
%           ( G1 -> E0 = [K1-(V1-Src1)|E1] ; E0 = E1 ), ..., En = Tail.
%
%   Tail is [] or, for an action that forgets fluents, [forget(Keys)].

effects_body([], Tail, Tail, true).
effects_body([step(Pre, none)|Steps], Tail, Effects0, (Pre, Body)) :- !,
    effects_body(Steps, Tail, Effects0, Body).
effects_body([step(G, E)|Steps], Tail, Effects0, (Step, Body)) :-
    Step = (   G
           ->  Effects0 = [E|Effects1]
           ;   Effects0 = Effects1
           ),
    effects_body(Steps, Tail, Effects1, Body).

%   forget(A, F): the keys of the fluents A makes unknown.

forget_keys(M, A, Keys) :-
    findall(Key,
            ( clause(M:forget(A, F0), B, Ref),
              M:'$golog_src'(Ref, Src),
              in_src(Src, bounded_call(M, B)),
              forget_key(M, Src, F0, Key)
            ),
            Keys0),
    sort(Keys0, Keys).

forget_key(M, Src, F0, Key) :-
    (   ground(F0)
    ->  (   M:'$golog_fluent'(F0, I)
        ->  Key = I
        ;   open_family(M, F0)
        ->  Key = open(F0)
        ;   at(Src, undeclared_fluent(F0))
        )
    ;   open_family(M, F0)
    ->  at(Src, open_law(F0))
    ;   copy_term(F0, F),
        M:'$golog_fluent'(F, Key)
    ).

at(Src, What) :-
    throw(error(qgolog(at(Src, What)), _)).

in_src(Src, Goal) :-
    catch(Goal, error(qgolog(What), C), relocate(Src, What, C)).

relocate(_, at(Src, What), C) :- !,
    throw(error(qgolog(at(Src, What)), C)).
relocate(Src, What, C) :-
    throw(error(qgolog(at(Src, What)), C)).

prolog:message(error(qgolog(too_many_actions(P0, Max)), _)) -->
    { copy_term(P0, P),
      numbervars(P, 0, _, [singletons(true)]) },
    [ 'The declarations of prim_action/1 give more than ~D actions matching ~p (maybe infinitely many); raise the limit with the Prolog flag qgolog_max_actions.'-[Max, P] ].
prolog:message(error(qgolog(open_law(F)), _)) -->
    [ 'the law changes every instance of the open fluent ~p; name the instances (bind its arguments in the law''s body or action).'-[F] ].
