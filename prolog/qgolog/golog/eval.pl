:- module(qgolog_golog_eval,
          [ holds/3,                    % +Domain, +Cond, +State
            fluent_value/4,             % +Domain, +Expr, +State, -Value
            holds_values/3,             % +Domain, +Cond, +Values
            condition_goal/4,           % +Domain, +Cond, +Values, -Goal
            local_goal/3,               % +Domain, +Goal0, -Goal
            rename_local/3,             % +Vars, +Term, -Renamed
            condition_check/2,          % +Domain, +Cond
            safe_builtin/1              % ?PredicateIndicator
          ]).

/** <module> Conditions of a domain, evaluated against a state

A condition is one of

    true, false
    and(C1, C2)  or(C1, C2)  neg(C)  impl(C1, C2)  equiv(C1, C2)
    (C1, C2)  (C1 ; C2)  \+ C      (Prolog spellings of and, or, neg)
    some(V, C)   all(V, C)         V a variable or a list of variables
    X = Y  X \= Y  X == Y  X \== Y
    E1 < E2  E1 > E2  E1 =< E2  E1 >= E2  E1 =:= E2  E1 =\= E2
    X is E
    Fluent                         a relational fluent: holds if true
    Goal                           a static predicate of the domain (or a
                                   safe builtin such as between/3)

Fluent terms may appear anywhere inside the arguments (`N is large(X) -
0.25`, `(medium(X)+0.25) > 0.5`, `believe(X) = zero`): they are replaced by
their value in the state.  A term is a fluent when its name and arity
match a declared fluent of the domain.

`some(V, C)` holds if C has a solution for some value of V (so its range
is what the static predicates or fluents inside C enumerate:
`some(X, and(col(X), large(X) > 0.5))`).  `all(V, and(R, C))` and
`all(V, impl(R, C))` hold if C holds for every solution of the range R.
Other forms of all/2 are rejected when the domain is loaded.

Conditions are compiled to Prolog goals over the state's value vector
(condition_goal/4); the domain loader compiles preconditions and causal
laws once, per ground action.  holds/3 and holds_values/3 compile a
ground condition once and keep the compiled clause in the domain module
(`$golog_cond/3`); other conditions are compiled and called each time.
*/

:- use_module(library(error)).
:- use_module(library(lists)).
:- use_module(library(apply)).
:- use_module(library(qgolog/golog/state)).

:- multifile prolog:message//1.

%!  holds(+Domain:atom, +Cond, +State) is semidet.
%
%   Cond holds in State (first solution; bindings are kept).

holds(Domain, Cond, State) :-
    state_values(State, Values),
    once(holds_values(Domain, Cond, Values)).

%!  holds_values(+Domain, +Cond, +Values) is nondet.
%
%   Cond holds for the value vector Values (all solutions, so callers
%   that want bindings of some/2-like conditions can enumerate them).

holds_values(Domain, Cond, Values) :-
    (   ground(Cond)
    ->  term_hash(Cond, Hash),
        (   Domain:'$golog_cond_known'(Hash, Cond)
        ->  true
        ;   cache_condition(Domain, Hash, Cond)
        ),
        Domain:'$golog_cond'(Hash, Cond, Values)
    ;   condition_goal(Domain, Cond, Values, Goal),
        call(Goal)
    ).

%   Ground conditions of programs (tests, if and while conditions) are
%   compiled once into a clause of the domain module, like the laws;
%   this is a cache of compiled code, not search state.

cache_condition(Domain, Hash, Cond) :-
    condition_goal(Domain, Cond, Values, Goal0),
    local_goal(Domain, Goal0, Goal),
    with_mutex(golog_condition_cache,
               (   Domain:'$golog_cond_known'(Hash, Cond)
               ->  true
               ;   assertz(Domain:('$golog_cond'(Hash, Cond, Values) :- Goal)),
                   assertz(Domain:'$golog_cond_known'(Hash, Cond))
               )).

%!  fluent_value(+Domain, +Expr, +State, -Value) is semidet.
%
%   Value is Expr with its fluents replaced by their values in State;
%   an arithmetic expression is evaluated.

fluent_value(Domain, Expr, State, Value) :-
    state_values(State, Values),
    (   arithmetic_expression(Domain, Expr)
    ->  expr_goal(Expr, Domain, Values, Goal, V),
        call(Goal),
        Value is V
    ;   term_goal(Expr, Domain, Values, Goal, Value),
        call(Goal)
    ).

arithmetic_expression(Domain, Expr) :-
    compound(Expr),
    \+ fluent_term(Domain, Expr, _),
    functor(Expr, N, A),
    current_arithmetic_function(Head),
    functor(Head, N, A),
    !.

%!  local_goal(+Domain, +Goal0, -Goal) is det.
%
%   Goal is Goal0 with the qualifications `Domain:G` dropped, for a
%   clause that is asserted into Domain itself: there they mean the
%   same, and SWI-Prolog refuses clauses that name a temporary module
%   (qgolog_golog_domain:with_domain_from_clauses/4 builds domains in one).

local_goal(Domain, Goal0, Goal) :-
    (   var(Goal0)
    ->  Goal = Goal0
    ;   Goal0 = M:G0, M == Domain
    ->  local_goal(Domain, G0, Goal)
    ;   compound(Goal0)
    ->  compound_name_arguments(Goal0, Name, Args0),
        maplist(local_goal(Domain), Args0, Args),
        compound_name_arguments(Goal, Name, Args)
    ;   Goal = Goal0
    ).

%!  condition_goal(+Domain, +Cond, +Values, -Goal) is det.
%
%   Goal is a Prolog goal that succeeds iff Cond holds for the value
%   vector Values.  Static predicates are called in Domain.

condition_goal(Domain, Cond, Values, Goal) :-
    cond_goal(Cond, Domain, Values, Goal).

cond_goal(C, M, Vals, G) :-
    var(C),
    !,
    G = qgolog_golog_eval:holds_values(M, C, Vals).
cond_goal(true, _, _, true) :- !.
cond_goal(false, _, _, fail) :- !.
cond_goal(and(A, B), M, Vals, (GA, GB)) :- !,
    cond_goal(A, M, Vals, GA),
    cond_goal(B, M, Vals, GB).
cond_goal((A, B), M, Vals, G) :- !,
    cond_goal(and(A, B), M, Vals, G).
cond_goal(or(A, B), M, Vals, (GA ; GB)) :- !,
    cond_goal(A, M, Vals, GA),
    cond_goal(B, M, Vals, GB).
cond_goal((A ; B), M, Vals, G) :- !,
    cond_goal(or(A, B), M, Vals, G).
cond_goal(neg(A), M, Vals, \+ GA) :- !,
    cond_goal(A, M, Vals, GA).
cond_goal(\+ A, M, Vals, G) :- !,
    cond_goal(neg(A), M, Vals, G).
cond_goal(impl(A, B), M, Vals, (\+ GA ; GB)) :- !,
    cond_goal(A, M, Vals, GA),
    cond_goal(B, M, Vals, GB).
cond_goal(equiv(A, B), M, Vals, ((GA, GB) ; (\+ GA, \+ GB))) :- !,
    cond_goal(A, M, Vals, GA),
    cond_goal(B, M, Vals, GB).
cond_goal(some(V, C), M, Vals, G) :- !,
    rename_local(V, C, C1),
    cond_goal(C1, M, Vals, G).
cond_goal(all(V, C), M, Vals, forall(GR, GB)) :- !,
    rename_local(V, C, C1),
    (   all_range(C1, R, B)
    ->  cond_goal(R, M, Vals, GR),
        cond_goal(B, M, Vals, GB)
    ;   throw(error(qgolog(all_needs_range(all(V, C))), _))
    ).
cond_goal(C, M, Vals, G) :-
    comparison(C, Op, L, R),
    !,
    expr_goal(L, M, Vals, GL, VL),
    expr_goal(R, M, Vals, GR, VR),
    Test =.. [Op, VL, VR],
    conj([GL, GR, Test], G).
cond_goal(X is E, M, Vals, G) :- !,
    term_goal(X, M, Vals, GX, VX),
    expr_goal(E, M, Vals, GE, VE),
    conj([GX, GE, VX is VE], G).
cond_goal(C, M, Vals, G) :-
    term_relation(C, Op, L, R),
    !,
    term_goal(L, M, Vals, GL, VL),
    term_goal(R, M, Vals, GR, VR),
    Test =.. [Op, VL, VR],
    conj([GL, GR, Test], G).
cond_goal(C, M, Vals, G) :-
    fluent_term(M, C, _),
    !,
    fluent_goal(C, M, Vals, GF, V),
    conj([GF, V == true], G).
cond_goal(C, M, Vals, G) :-
    callable(C),
    !,
    C =.. [N|Args0],
    maplist(arg_goal(M, Vals), Args0, Gs, Args),
    C1 =.. [N|Args],
    append(Gs, [M:C1], All),
    conj(All, G).
cond_goal(C, _, _, _) :-
    throw(error(qgolog(bad_condition(C)), _)).

arg_goal(M, Vals, A, G, V) :-
    term_goal(A, M, Vals, G, V).

all_range(and(R, B), R, B).
all_range(impl(R, B), R, B).
all_range((R, B), R, B).

comparison(L < R, <, L, R).
comparison(L > R, >, L, R).
comparison(L =< R, =<, L, R).
comparison(L >= R, >=, L, R).
comparison(L =:= R, =:=, L, R).
comparison(L =\= R, =\=, L, R).

term_relation(L = R, =, L, R).
term_relation(L \= R, \=, L, R).
term_relation(L == R, ==, L, R).
term_relation(L \== R, \==, L, R).

%!  rename_local(+V, +C, -C1) is det.
%
%   C1 is C with the variables of V fresh and all other variables shared
%   (the local variable of some/all here, of pi in qgolog_golog_trans).

rename_local(V, C, C1) :-
    term_variables(V, Local),
    term_variables(C, All),
    exclude_vars(All, Local, Outer),
    copy_term(Outer+C, Outer1+C1),
    Outer1 = Outer.

exclude_vars([], _, []).
exclude_vars([X|Xs], Local, Out) :-
    (   member(Y, Local), Y == X
    ->  Out = Out1
    ;   Out = [X|Out1]
    ),
    exclude_vars(Xs, Local, Out1).

%   expr_goal(+Expr, +M, +Vals, -Goal, -Value): Value is Expr with fluents
%   replaced, for arithmetic.

expr_goal(E, _, _, true, E) :-
    ( var(E) ; number(E) ),
    !.
expr_goal(E, M, Vals, G, V) :-
    fluent_term(M, E, _),
    !,
    fluent_goal(E, M, Vals, G, V).
expr_goal(E, M, Vals, G, V) :-
    compound(E),
    !,
    E =.. [N|Args],
    maplist(expr_arg(M, Vals), Args, Gs, Vs),
    V =.. [N|Vs],
    conj(Gs, G).
expr_goal(E, _, _, true, E).

expr_arg(M, Vals, A, G, V) :-
    expr_goal(A, M, Vals, G, V).

%   term_goal(+Term, +M, +Vals, -Goal, -Value): Value is Term with fluents
%   replaced by their values (no arithmetic).

term_goal(T, _, _, true, T) :-
    \+ compound(T),
    \+ atom(T),
    !.
term_goal(T, M, Vals, G, V) :-
    fluent_term(M, T, _),
    !,
    fluent_goal(T, M, Vals, G, V).
term_goal(T, M, Vals, G, V) :-
    compound(T),
    !,
    T =.. [N|Args],
    maplist(arg_goal(M, Vals), Args, Gs, Vs),
    V =.. [N|Vs],
    conj(Gs, G).
term_goal(T, _, _, true, T).

%   fluent_goal(+F, +M, +Vals, -Goal, -Value): the value of fluent term F.
%   A ground fluent is resolved to its index now.

fluent_goal(F, M, Vals, G, V) :-
    F =.. [N|Args0],
    maplist(arg_goal(M, Vals), Args0, Gs, Args),
    F1 =.. [N|Args],
    conj(Gs, GA),
    (   GA == true,
        ground(F1),
        M:'$golog_fluent'(F1, I)
    ->  G = arg(I, Vals, V)
    ;   conj([GA, qgolog_golog_state:fluent_value_in(M, F1, Vals, V)], G)
    ).

fluent_term(M, T, Kind) :-
    callable(T),
    functor(T, N, A),
    M:'$golog_fluent_functor'(N, A, Kind).

conj(Gs0, G) :-
    exclude(==(true), Gs0, Gs),
    conj_(Gs, G).

conj_([], true).
conj_([G], G) :- !.
conj_([G|Gs], (G, G1)) :-
    conj_(Gs, G1).

%!  condition_check(+Domain, +Cond) is det.
%
%   Check the shape of Cond at load time: every atom is a construct, a
%   fluent, a static predicate of Domain or a safe builtin.
%
%   @error qgolog(unknown_condition(PI)) for an unknown atom,
%   qgolog(all_needs_range(C)) for an all/2 without a range.

condition_check(_, C) :-
    var(C),
    !.
condition_check(_, true) :- !.
condition_check(_, false) :- !.
condition_check(M, C) :-
    connective(C, Parts),
    !,
    maplist(condition_check(M), Parts).
condition_check(M, some(_, C)) :- !,
    condition_check(M, C).
condition_check(M, all(V, C)) :- !,
    (   all_range(C, _, _)
    ->  condition_check(M, C)
    ;   throw(error(qgolog(all_needs_range(all(V, C))), _))
    ).
condition_check(M, C) :-
    (   comparison(C, _, L, R)
    ;   C = (L is R)
    ;   term_relation(C, _, L, R)
    ),
    !,
    term_check(M, L),
    term_check(M, R).
condition_check(M, C) :-
    fluent_term(M, C, _),
    !,
    C =.. [_|Args],
    maplist(term_check(M), Args).
condition_check(M, C) :-
    callable(C),
    functor(C, N, A),
    (   M:'$golog_static'(N, A)
    ;   safe_builtin(N/A)
    ),
    !,
    C =.. [_|Args],
    maplist(term_check(M), Args).
condition_check(_, C) :-
    callable(C),
    !,
    functor(C, N, A),
    throw(error(qgolog(unknown_condition(N/A)), _)).
condition_check(_, C) :-
    throw(error(qgolog(bad_condition(C)), _)).

connective(and(A, B), [A, B]).
connective(or(A, B), [A, B]).
connective(impl(A, B), [A, B]).
connective(equiv(A, B), [A, B]).
connective((A, B), [A, B]).
connective((A ; B), [A, B]).
connective(neg(A), [A]).
connective(\+ A, [A]).

%   Arguments: fluent terms inside are checked recursively; other terms
%   are data.

term_check(_, T) :-
    \+ compound(T),
    !.
term_check(M, T) :-
    T =.. [_|Args],
    maplist(term_check(M), Args).

%!  safe_builtin(?PI) is nondet.
%
%   Builtins that static predicates and conditions of a domain file may
%   call.  Nothing else outside the domain file is ever called.

safe_builtin(PI) :-
    safe_builtin_(PI).

safe_builtin_(true/0).
safe_builtin_(fail/0).
safe_builtin_(false/0).
safe_builtin_(!/0).
safe_builtin_((=)/2).
safe_builtin_((\=)/2).
safe_builtin_((==)/2).
safe_builtin_((\==)/2).
safe_builtin_((@<)/2).
safe_builtin_((@>)/2).
safe_builtin_((@=<)/2).
safe_builtin_((@>=)/2).
safe_builtin_(compare/3).
safe_builtin_((is)/2).
safe_builtin_((=:=)/2).
safe_builtin_((=\=)/2).
safe_builtin_((<)/2).
safe_builtin_((>)/2).
safe_builtin_((=<)/2).
safe_builtin_((>=)/2).
safe_builtin_((',')/2).
safe_builtin_((;)/2).
safe_builtin_((->)/2).
safe_builtin_((*->)/2).
safe_builtin_((\+)/1).
safe_builtin_(between/3).
safe_builtin_(succ/2).
safe_builtin_(plus/3).
safe_builtin_(member/2).
safe_builtin_(memberchk/2).
safe_builtin_(nth0/3).
safe_builtin_(nth1/3).
safe_builtin_(length/2).
safe_builtin_(append/3).
safe_builtin_(last/2).
safe_builtin_(reverse/2).
safe_builtin_(msort/2).
safe_builtin_(sort/2).
safe_builtin_(sort/4).
safe_builtin_(sum_list/2).
safe_builtin_(max_list/2).
safe_builtin_(min_list/2).
safe_builtin_(numlist/3).
safe_builtin_(select/3).
safe_builtin_(selectchk/3).
safe_builtin_(subtract/3).
safe_builtin_(atom/1).
safe_builtin_(number/1).
safe_builtin_(integer/1).
safe_builtin_(float/1).
safe_builtin_(var/1).
safe_builtin_(nonvar/1).
safe_builtin_(ground/1).
safe_builtin_(atomic/1).
safe_builtin_(compound/1).
safe_builtin_(callable/1).
safe_builtin_(is_list/1).
safe_builtin_(functor/3).
safe_builtin_(arg/3).
safe_builtin_((=..)/2).
safe_builtin_(atom_concat/3).
safe_builtin_(atom_number/2).
safe_builtin_(atom_length/2).
safe_builtin_(sub_atom/5).
safe_builtin_(atom_chars/2).
safe_builtin_(atom_codes/2).
safe_builtin_(findall/3).
safe_builtin_(forall/2).
safe_builtin_(aggregate_all/3).

prolog:message(error(qgolog(all_needs_range(C)), _)) -->
    [ 'The condition ~p needs a range: write all(V, and(Range, C)) or all(V, impl(Range, C)).'-[C] ].
prolog:message(error(qgolog(unknown_condition(PI)), _)) -->
    [ '~q in a condition is neither a fluent, a construct nor a predicate of the domain.'-[PI] ].
prolog:message(error(qgolog(bad_condition(C)), _)) -->
    [ '~p is not a condition.'-[C] ].
