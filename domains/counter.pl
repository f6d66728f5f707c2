/*  A counter and a lamp: the "write your own domain" example of QGolog.

    Run it:
        bin/qgolog run domains/counter.pl --format json
        bin/qgolog run domains/counter.pl --proc 'reach_shortest(7)'
        bin/qgolog run domains/counter.pl --proc 'reach(7)' --offline

    The counter holds a number from 0 to 9; add(N) adds 1, 2 or 3 to it,
    as long as the result stays at most 9.  A lamp can be switched on and
    off; it may only be switched on when the count is even.
*/

% Static predicates: ordinary Prolog facts and rules, never changing.
step(N) :- N = 1 ; N = 2 ; N = 3.
limit(9).

% Primitive actions.  add(N) for each step; the declaration enumerates
% add(1), add(2), add(3) in this order, which is the order search tries them.
prim_action(add(N)) :- step(N).
prim_action(switch_on).
prim_action(switch_off).

% Fluents: a functional fluent (a number) and a relational one (true/false).
prim_fluent(count).
rel_fluent(lamp_on).

% Preconditions: poss(Action, Condition).
poss(add(N), and(step(N), (count + N) =< 9)).
poss(switch_on, and(neg(lamp_on), 0 =:= count mod 2)).
poss(switch_off, lamp_on).

% Causal laws, evaluated in the situation before the action.
% causal_val/4 is the paper's spelling; causes_val/4 (IndiGolog's) is the same.
causal_val(add(N), count, V, V is count + N).
causes_true(switch_on, lamp_on, true).
causes_false(switch_off, lamp_on, true).

% The initial situation.
initially(count, 0).
initially(lamp_on, false).

% Procedures.  main: count up to at least 7 with a while and a pi, then
% make sure the lamp is on.  shortest/1 looks ahead and commits to the
% shortest such execution (without it, `run` would commit to add(1)
% seven times, reach 7, and find that the lamp cannot be switched on).
proc(main, shortest([ while(count < 7, pi(N, add(N))),
                      if(lamp_on, [], switch_on) ])).

% reach(Target): the count is exactly Target, with the lamp off.  Online,
% run it inside a search: search(reach(7)) (IndiGolog's depth-first
% search: add(1) seven times) or shortest(reach(7)) (add(1), add(3),
% add(3)); `run --offline --proc 'reach(7)'` searches the whole procedure.
proc(reach(T), [ star(pi(N, add(N))),
                 ?(and(count = T, neg(lamp_on))) ]).
proc(reach_dfs(T), search(reach(T))).
proc(reach_shortest(T), shortest(reach(T))).

% Example queries (after qgolog_golog_domain:domain_load('domains/counter.pl', D)):
%   ?- search_program(D, main, [], R).
%   R = found([add(2), add(3), add(3), switch_on], _, _).
%   (add(1),add(3),add(3) stops the loop at 7, which is odd, so the lamp
%   cannot be switched on; add(2),add(3),add(3) gives 8.)
