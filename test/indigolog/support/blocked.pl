/*  Vectors the engine does not run (measured with
    test/test_indigolog_vectors.pl): blocked_vector(Id, Interpreter, What).
    What names the construct the vector exercises and why QGolog stops.
    116 of the 118 vectors run as IndiGolog runs them.
*/

%   The two vectors below are differences QGolog keeps on purpose
%   (docs/ENGINE.md, "Conditions"): QGolog's states carry no history, so
%   done/1 is not a condition; and all/2 over an unranged variable is
%   refused with one sentence, because "for all values" cannot be
%   computed without a range (IndiGolog has no clause for it either).
blocked_vector(b_done, main, 'done/1 (action in the history): QGolog states carry no history; documented difference').
blocked_vector(c_all_atom, main, 'all(n, C) without a range: refused with one sentence; documented difference').
